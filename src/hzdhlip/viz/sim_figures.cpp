// The figures of a walking run drawn from its CSV log (sim_figures.hpp).
#include "hzdhlip/viz/sim_figures.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "hzdhlip/sim/log_reader.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::viz {
namespace fs = std::filesystem;
namespace {

std::vector<double> slice(const std::vector<double>& v, std::size_t i0, std::size_t i1) {
  return std::vector<double>(v.begin() + static_cast<long>(i0), v.begin() + static_cast<long>(i1));
}

std::string speed(double v) { return fmt::format("{:.2f} m/s", v); }

}  // namespace

SimLog readSimLog(const fs::path& csv) {
  const sim::LogTable table = sim::readLog(csv);
  SimLog log;
  for (auto [name, out] : {std::pair{"t", &log.t},
                           {"cmd_vx", &log.cmd_vx},
                           {"cmd_vy", &log.cmd_vy},
                           {"cmd_yaw_rate", &log.cmd_yaw_rate},
                           {"stance_foot_x", &log.stance_foot_x},
                           {"stance_foot_y", &log.stance_foot_y},
                           {"heading", &log.heading},
                           {"com_x", &log.com_x},
                           {"com_y", &log.com_y},
                           {"com_vx", &log.com_vx},
                           {"com_vy", &log.com_vy},
                           {"torso_yaw", &log.torso_yaw},
                           {"fx", &log.fx},
                           {"fy", &log.fy},
                           {"fz", &log.fz}}) {
    *out = table.column(name);
  }
  if (table.has("stance_foot_z")) log.stance_foot_z = table.column("stance_foot_z");  // optional
  for (const double s : table.column("steps")) log.steps.push_back(static_cast<int>(std::lround(s)));
  return log;
}

std::vector<double> yawRate(const SimLog& log) {
  const std::size_t n = log.size();
  std::vector<double> rate(n, 0.0);
  if (n < 2) return rate;
  std::vector<double> yaw(log.torso_yaw);
  for (std::size_t i = 1; i < n; ++i) {  // unwrap
    double d = yaw[i] - yaw[i - 1];
    d -= 2 * M_PI * std::round(d / (2 * M_PI));
    yaw[i] = yaw[i - 1] + d;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    const double dt = log.t[b] - log.t[a];
    rate[i] = dt > 0 ? (yaw[b] - yaw[a]) / dt : 0.0;
  }
  return rate;
}

Touchdowns touchdowns(const SimLog& log) {
  Touchdowns td;
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log.steps[i] == log.steps[i - 1]) continue;
    const double dx = log.stance_foot_x[i] - log.stance_foot_x[i - 1];
    const double dy = log.stance_foot_y[i] - log.stance_foot_y[i - 1];
    const double h = log.heading[i];
    td.t.push_back(log.t[i]);
    td.width.push_back(std::abs(-std::sin(h) * dx + std::cos(h) * dy));
  }
  return td;
}

std::vector<PushWindow> pushWindows(const SimLog& log) {
  std::vector<PushWindow> out;
  const std::size_t n = log.size();
  const double dt = n > 1 ? (log.t.back() - log.t.front()) / static_cast<double>(n - 1) : 0.0;
  bool on = false;
  for (std::size_t i = 0; i < n; ++i) {
    const bool push = std::abs(log.fx[i]) + std::abs(log.fy[i]) + std::abs(log.fz[i]) > 0;
    if (push && !on) out.push_back({log.t[i], log.t[i]});
    if (push) out.back().t_end = log.t[i] + dt;
    on = push;
  }
  return out;
}

std::string scenarioTerrainType(const fs::path& scenario_yaml) { return sim::loadScenario(scenario_yaml).terrain; }

std::vector<fs::path> writeSimFigures(const fs::path& dir, const fs::path& csv, const GaitLibrary& library,
                                      const fs::path& scenario_yaml, const SimFigureOptions& options,
                                      const std::string& title_prefix) {
  if (library.gaits.empty()) throw InputError("writeSimFigures: the gait library has no gaits");
  const SimLog log = readSimLog(csv);
  if (log.size() < 2) throw InputError(csv.string() + ": the CSV log has fewer than two rows");
  const std::string terrain = scenarioTerrainType(scenario_yaml);
  const std::string title = title_prefix.empty() ? scenario_yaml.stem().string() : title_prefix;
  const double window = options.window > 0 ? options.window : library.gaits.front().period;
  if (!(window > 0)) throw InputError("writeSimFigures: expected a moving-average window > 0 s");

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    throw InputError(dir.string() + ": cannot create the directory" + (ec ? ": " + ec.message() : ""));
  }
  std::vector<fs::path> written;

  // Phase portrait: the last finished steps, and the nominal orbit of the blended gait at
  // the mean command over them.
  {
    std::vector<Series> sx = splitSteps(log.com_x, log.com_vx, log.steps, options.phase_steps);
    std::vector<Series> sy = splitSteps(log.com_y, log.com_vy, log.steps, options.phase_steps);
    // The step indices those series came from: the distinct values before the last one.
    std::vector<int> order;
    for (std::size_t i = 0; i < log.size(); ++i) {
      if (order.empty() || order.back() != log.steps[i]) order.push_back(log.steps[i]);
    }
    if (!order.empty()) order.pop_back();  // unfinished
    if (options.phase_steps > 0 && order.size() > options.phase_steps) {
      order.erase(order.begin(), order.end() - static_cast<long>(options.phase_steps));
    }
    const std::set<int> kept(order.begin(), order.end());
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < log.size(); ++i) {
      if (kept.empty() || kept.count(log.steps[i])) {
        sum += log.cmd_vx[i];
        ++count;
      }
    }
    const double vx_mean = count ? sum / count : 0.0;
    PhasePlane px{sx, {}}, py{sy, {}};
    std::string nominal_note;
    try {
      const Gait gait = interpolate(library, vx_mean);
      // Labelled by what the library is (HZD or the synthetic stand-in), not "blended".
      const std::string origin = libraryOrigin(library);
      const NominalOrbit orbit = nominalOrbit(gait, origin);
      px.nominal = orbit.x;
      py.nominal = orbit.y;
      nominal_note = fmt::format(", nominal orbit of the {}library gait at vx = {}",
                                 origin.empty() || origin == "mixed" ? "" : origin + " ", speed(gait.vx));
    } catch (const InputError& e) {
      spdlog::warn("plots: no nominal orbit in the phase portrait: {}", e.what());
    }
    if (!px.steps.empty() || !px.nominal.empty()) {
      const fs::path f = dir / "phase_portrait.png";
      plotPhasePortrait(f,
                        fmt::format("{}: COM phase portrait, last {} steps{}", title, order.size(),
                                    nominal_note),
                        px, py);
      written.push_back(f);
    } else {
      spdlog::warn("plots: no finished step and no nominal orbit: phase_portrait.png not written");
    }
  }

  // Velocity tracking: forward, lateral, yaw rate.
  {
    const fs::path f = dir / "velocity_tracking.png";
    plotTrackingPanels(f, title + ": velocity tracking", log.t,
                       {{"a) forward velocity", "COM velocity x [m/s]", log.cmd_vx, log.com_vx},
                        {"b) lateral velocity", "COM velocity y [m/s]", log.cmd_vy, log.com_vy},
                        {"c) yaw rate", "torso yaw rate [rad/s]", log.cmd_yaw_rate, yawRate(log)}},
                       window);
    written.push_back(f);
  }

  // Push recovery.
  const std::vector<PushWindow> pushes = pushWindows(log);
  if (!pushes.empty()) {
    const double t0 = std::max(log.t.front(), pushes.front().t_start - 2.0);
    const double t1 = std::min(log.t.back(), pushes.back().t_end + 4.0);
    std::size_t i0 = 0, i1 = log.size();
    while (i0 < log.size() && log.t[i0] < t0) ++i0;
    while (i1 > i0 && log.t[i1 - 1] > t1) --i1;
    const Touchdowns all = touchdowns(log);
    Touchdowns td;
    for (std::size_t k = 0; k < all.t.size(); ++k) {
      if (all.t[k] >= t0 && all.t[k] <= t1) {
        td.t.push_back(all.t[k]);
        td.width.push_back(all.width[k]);
      }
    }
    if (i1 > i0 && !td.t.empty()) {
      const fs::path f = dir / "push_recovery.png";
      plotPushRecovery(f, title + ": push recovery", slice(log.t, i0, i1), slice(log.com_vy, i0, i1), td.t,
                       td.width, pushes);
      written.push_back(f);
    } else {
      spdlog::warn("plots: no touchdown around the push: push_recovery.png not written");
    }
  }

  // Terrain.
  if (terrain != "flat") {
    const fs::path f = dir / "terrain_tracking.png";
    plotTerrainTracking(f, title + ": velocity tracking on " + terrain + " terrain", log.t, log.cmd_vx,
                        log.com_vx, log.cmd_vy, log.com_vy, window, log.stance_foot_z);
    written.push_back(f);
  }
  return written;
}

}  // namespace hzdhlip::viz
