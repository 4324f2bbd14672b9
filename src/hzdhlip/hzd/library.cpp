#include "hzdhlip/hzd/library.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::hzd {
namespace {

double parseNumber(const std::string& s, const std::string& text) {
  size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(s, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != s.size() || s.empty() || !std::isfinite(v)) {
    throw InputError("speed range '" + text + "': '" + s + "' is not a number (expected MIN:STEP:MAX)");
  }
  return v;
}

}  // namespace

std::vector<double> parseSpeedRange(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ':')) parts.push_back(part);
  if (parts.size() == 1) return {parseNumber(parts[0], text)};
  if (parts.size() != 3) throw InputError("speed range '" + text + "': expected MIN:STEP:MAX");
  const double lo = parseNumber(parts[0], text), step = parseNumber(parts[1], text), hi = parseNumber(parts[2], text);
  if (step <= 0) throw InputError("speed range '" + text + "': STEP must be positive");
  if (hi < lo) throw InputError("speed range '" + text + "': MAX is below MIN");
  const int count = static_cast<int>(std::floor((hi - lo) / step + 1e-3)) + 1;
  if (count > 1000) throw InputError("speed range '" + text + "': more than 1000 speeds");
  std::vector<double> v;
  for (int i = 0; i < count; ++i) {
    double x = lo + i * step;
    x = std::round(x * 1e9) / 1e9;  // 0.1 * 3 -> 0.3, not 0.30000000000000004
    v.push_back(x == 0 ? 0.0 : x);
  }
  return v;
}

std::vector<SolveStep> solveOrder(const std::vector<double>& speeds) {
  std::vector<int> idx(speeds.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return speeds[a] < speeds[b]; });
  if (idx.empty()) return {};
  // Start: nearest 0.
  int start = 0;
  for (size_t i = 1; i < idx.size(); ++i) {
    if (std::abs(speeds[idx[i]]) < std::abs(speeds[idx[start]])) start = static_cast<int>(i);
  }
  std::vector<SolveStep> order{{idx[start], -1}};
  for (size_t i = start + 1; i < idx.size(); ++i) order.push_back({idx[i], idx[i - 1]});
  for (int i = start - 1; i >= 0; --i) order.push_back({idx[i], idx[i + 1]});
  return order;
}

LibraryResult buildLibrary(const Biped& biped, const HzdConfig& config, const std::vector<double>& speeds,
                           const LibraryProgress& progress, const IterationCallback& iteration) {
  LibraryResult r;
  r.library.model = biped.name;
  std::map<int, Eigen::VectorXd> solved;  // speed index -> solution vector
  std::map<int, Gait> gaits;
  const auto order = solveOrder(speeds);
  // Problems are built up front: a bad request fails before any solve.
  std::vector<std::unique_ptr<GaitProblem>> problems(speeds.size());
  for (size_t i = 0; i < speeds.size(); ++i) problems[i] = std::make_unique<GaitProblem>(biped, config, speeds[i]);
  int position = 0;
  for (const SolveStep& st : order) {
    const GaitProblem& p = *problems[st.index];
    LibraryEntry e;
    e.vx = speeds[st.index];
    // Warm start: the neighbour, or the nearest solved speed.
    const Eigen::VectorXd* warm = nullptr;
    if (st.neighbour >= 0 && solved.count(st.neighbour)) {
      warm = &solved.at(st.neighbour);
    } else {
      double best = 1e300;
      for (const auto& [i, x] : solved) {
        const double d = std::abs(speeds[i] - e.vx);
        if (d < best) {
          best = d;
          warm = &x;
        }
      }
    }
    e.warm_started = warm != nullptr;
    if (progress) progress(position, static_cast<int>(order.size()), e, false);
    SolveOptions so;
    so.warm_start = warm;
    so.progress = iteration;
    e.solution = solveGait(p, so);
    if (!e.solution.success && warm) {
      e.retried_cold = true;
      so.warm_start = nullptr;
      e.solution = solveGait(p, so);
    }
    if (e.solution.success) {
      solved[st.index] = e.solution.x;
      gaits[st.index] = toGait(p, e.solution);
    } else {
      r.failed.push_back(e.vx);
    }
    ++position;
    if (progress) progress(position, static_cast<int>(order.size()), e, true);
    r.entries.push_back(std::move(e));
  }
  std::vector<std::pair<double, int>> by_speed;
  for (const auto& [i, g] : gaits) by_speed.push_back({speeds[i], i});
  std::sort(by_speed.begin(), by_speed.end());
  for (const auto& [v, i] : by_speed) r.library.gaits.push_back(gaits.at(i));
  std::sort(r.failed.begin(), r.failed.end());
  return r;
}

}  // namespace hzdhlip::hzd
