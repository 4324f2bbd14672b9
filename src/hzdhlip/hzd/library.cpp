// Generating a gait library over speeds, each gait warm-started from its neighbour (library.hpp).
#include "hzdhlip/hzd/library.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "hzdhlip/hzd/initial_guess.hpp"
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

std::string numberText(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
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
  // The count in double first: (MAX - MIN) / STEP can exceed any int (0:1e-300:1).
  const double span = std::floor((hi - lo) / step + 1e-3) + 1;
  if (!(span <= 1000)) throw InputError("speed range '" + text + "': more than 1000 speeds");
  const int count = static_cast<int>(span);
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
  std::map<int, GaitSolution> solved;  // speed index -> solution (vector and multipliers)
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
    const GaitSolution* warm = nullptr;
    if (st.neighbour >= 0 && solved.count(st.neighbour)) {
      warm = &solved.at(st.neighbour);
      e.warm_vx = speeds[st.neighbour];
    } else {
      double best = 1e300;
      for (const auto& [i, sol] : solved) {
        const double d = std::abs(speeds[i] - e.vx);
        if (d < best) {
          best = d;
          warm = &sol;
          e.warm_vx = speeds[i];
        }
      }
    }
    e.warm_started = warm != nullptr;
    if (progress) progress(position, static_cast<int>(order.size()), e, false);
    SolveOptions so;
    so.warm_start = warm ? &warm->x : nullptr;
    so.warm_multipliers = warm ? &warm->multipliers : nullptr;
    so.progress = iteration;
    e.solution = solveGait(p, so);
    if (!e.solution.success && warm) {
      e.retried_cold = true;
      so.warm_start = nullptr;
      e.solution = solveGait(p, so);
    }
    if (e.solution.success) {
      solved[st.index] = e.solution;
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

void checkLibraryCompatible(const GaitProblem& p, const GaitLibrary& existing) {
  const Biped& b = p.biped();
  const VariableLayout& L = p.layout();
  const HzdConfig& c = p.config();
  if (existing.gaits.empty()) throw InputError("the library has no gaits");
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  for (size_t i = 0; i < existing.gaits.size(); ++i) {
    const Gait& g = existing.gaits[i];
    const std::string where = "gaits[" + std::to_string(i) + "] (vx = " + numberText(g.vx) + "): ";
    try {
      checkInitGait(p, g);
    } catch (const InputError& e) {
      throw InputError(where + e.what());
    }
    auto fail = [&](const std::string& what, const std::string& got, const std::string& want) {
      throw InputError(where + what + " " + got + ", but the optimiser's is " + want +
                       " (use the model and --config the library was built with)");
    };
    if (g.model != b.name) fail("model", "'" + g.model + "'", "'" + b.name + "'");
    if (g.time.size() != L.nodes()) {
      fail("node count", std::to_string(g.time.size()), std::to_string(L.nodes()) + " (intervals " +
                                                            std::to_string(L.intervals) + ")");
    }
    bool outputs_match = g.outputs.size() == b.output_names.size();
    for (size_t o = 0; outputs_match && o < g.outputs.size(); ++o) {
      outputs_match = g.outputs[o].name == b.output_names[o] && static_cast<int>(g.outputs[o].coeffs.size()) == L.coeffs();
    }
    if (!outputs_match) {
      const int degree = g.outputs.empty() ? -1 : static_cast<int>(g.outputs.front().coeffs.size()) - 1;
      fail("outputs (names, degree)", std::to_string(g.outputs.size()) + " of degree " + std::to_string(degree),
           std::to_string(b.output_names.size()) + " of degree " + std::to_string(L.degree));
    }
    if (!same(g.period, L.period)) fail("period", numberText(g.period), numberText(L.period));
    if (!same(g.step_width, c.step_width)) fail("step_width", numberText(g.step_width), numberText(c.step_width));
    if (!same(g.z0, c.z0)) fail("z0", numberText(g.z0), numberText(c.z0));
    if (!same(g.vy, c.vy)) fail("vy", numberText(g.vy), numberText(c.vy));
  }
}

ExtendPick pickNextSpeed(const std::vector<double>& todo, const std::vector<bool>& done,
                         const std::vector<double>& available) {
  ExtendPick best;
  double best_d = 1e300;
  // Nearer first; ties: the positive speed, then the smaller |vx|, then the gait nearer 0
  // (and the earlier one in `available`).
  auto better = [&](double d, double v, double w) {
    if (best.speed < 0) return true;
    if (d < best_d - 1e-12) return true;
    if (d > best_d + 1e-12) return false;
    const double cur_v = todo[static_cast<size_t>(best.speed)], cur_w = available[static_cast<size_t>(best.from)];
    if ((v > 0) != (cur_v > 0)) return v > 0;
    if (std::abs(v) != std::abs(cur_v)) return std::abs(v) < std::abs(cur_v);
    return std::abs(w) < std::abs(cur_w);
  };
  for (size_t i = 0; i < todo.size(); ++i) {
    if (done[i]) continue;
    for (size_t j = 0; j < available.size(); ++j) {
      const double d = std::abs(todo[i] - available[j]);
      if (better(d, todo[i], available[j])) {
        best_d = d;
        best = {static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  return best;
}

LibraryResult extendLibrary(const Biped& biped, const HzdConfig& config, const GaitLibrary& existing,
                            const std::vector<double>& speeds, const LibraryProgress& progress,
                            const IterationCallback& iteration) {
  LibraryResult r;
  r.library.model = existing.model;
  // The speeds to solve: those not in the library yet (distinct).
  std::vector<double> todo;
  for (double v : speeds) {
    bool present = false;
    for (const Gait& g : existing.gaits) present = present || std::abs(g.vx - v) <= 1e-9;
    if (present) {
      if (std::find(r.kept.begin(), r.kept.end(), v) == r.kept.end()) r.kept.push_back(v);
    } else if (std::find(todo.begin(), todo.end(), v) == todo.end()) {
      todo.push_back(v);
    }
  }
  std::sort(r.kept.begin(), r.kept.end());
  // Problems are built and the library checked up front: a bad request fails before any solve.
  std::vector<std::unique_ptr<GaitProblem>> problems(todo.size());
  for (size_t i = 0; i < todo.size(); ++i) problems[i] = std::make_unique<GaitProblem>(biped, config, todo[i]);
  if (!problems.empty()) {
    checkLibraryCompatible(*problems.front(), existing);
  } else {
    checkLibraryCompatible(GaitProblem(biped, config, existing.gaits.front().vx), existing);
  }

  struct Solved {
    double vx;
    Eigen::VectorXd x;
    Multipliers multipliers;
    Gait gait;
  };
  std::vector<Solved> solved;
  std::vector<bool> done(todo.size(), false);
  const int total = static_cast<int>(todo.size());
  for (int position = 0; position < total; ++position) {
    // The unsolved speed nearest to an available gait (existing, then newly solved), and that gait.
    std::vector<double> available;
    for (const Gait& g : existing.gaits) available.push_back(g.vx);
    for (const Solved& sv : solved) available.push_back(sv.vx);
    const ExtendPick next = pickNextSpeed(todo, done, available);
    if (next.speed < 0) throw SolveError("extendLibrary: no gait to warm-start from");
    const int pick = next.speed;
    const int n_existing = static_cast<int>(existing.gaits.size());
    const int from_existing = next.from < n_existing ? next.from : -1;
    const int from_solved = next.from >= n_existing ? next.from - n_existing : -1;
    const double pick_w_vx = available[static_cast<size_t>(next.from)];
    done[pick] = true;
    const GaitProblem& p = *problems[pick];
    LibraryEntry e;
    e.vx = todo[pick];
    e.warm_started = true;
    e.warm_vx = pick_w_vx;
    if (progress) progress(position, total, e, false);
    SolveOptions so;
    so.progress = iteration;
    if (from_solved >= 0) {
      so.warm_start = &solved[from_solved].x;
      so.warm_multipliers = &solved[from_solved].multipliers;
    }
    if (from_existing >= 0) so.init_gait = &existing.gaits[from_existing];
    e.solution = solveGait(p, so);
    if (!e.solution.success) {
      e.retried_cold = true;
      so.warm_start = nullptr;
      so.init_gait = nullptr;
      e.solution = solveGait(p, so);
    }
    if (e.solution.success) {
      solved.push_back({e.vx, e.solution.x, e.solution.multipliers, toGait(p, e.solution)});
    } else {
      r.failed.push_back(e.vx);
    }
    if (progress) progress(position + 1, total, e, true);
    r.entries.push_back(std::move(e));
  }
  r.library.gaits = existing.gaits;
  for (const Solved& s : solved) r.library.gaits.push_back(s.gait);
  std::sort(r.library.gaits.begin(), r.library.gaits.end(), [](const Gait& a, const Gait& b) { return a.vx < b.vx; });
  std::sort(r.failed.begin(), r.failed.end());
  return r;
}

}  // namespace hzdhlip::hzd
