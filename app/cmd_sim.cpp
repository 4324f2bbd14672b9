// hzdhlip sim: runs a scenario in MuJoCo with the H-LIP-stabilised controller.
//
//   hzdhlip sim SCENARIO.yaml [--library FILE] [--model FILE] [--robot FILE]
//                             [--controller FILE] [--log FILE.csv] [--json]
//
// Scenario keys: docs/scenario-format.md. --json prints one object on stdout: fell,
// fall_reason, safe_stop, sim_time, steps, vx_rmse, vy_rmse, yaw_rate_rmse, distance,
// pushes [{t, recovered, recovery_steps}], realtime_factor, control_us_mean, control_us_max.
// Exit code 0 whether or not the robot fell (the result says so), 2 for bad input.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupSim(CLI::App& sub) {
  struct Opts {
    std::string scenario, library, model, robot, controller, log;
    bool json = false, quiet = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  sub.add_option("--library", o->library, "Gait library (default: the bundled one)");
  sub.add_option("--model", o->model, "MuJoCo scene (default: the robot file's)");
  sub.add_option("--robot", o->robot, "Robot file (default: data/models/adam/robot.yaml)");
  sub.add_option("--controller", o->controller, "Controller config (default: data/control/adam.yaml)");
  sub.add_option("--log", o->log, "Write a CSV log, one row per control tick");
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  sub.add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  return [o]() {
    const sim::Scenario sc = sim::loadScenario(o->scenario);
    const sim::SimSetup setup = sim::loadSimSetup(o->model, o->robot, o->library, o->controller);
    sim::SimOptions opt;
    opt.log = o->log;
    opt.progress = !o->quiet;
    const sim::SimResult r = sim::simulate(setup, sc, opt);
    nlohmann::json j;
    j["fell"] = r.fell;
    if (r.fell) j["fall_reason"] = r.fall_reason;
    j["safe_stop"] = r.safe_stop;
    j["sim_time"] = r.sim_time;
    j["steps"] = r.steps;
    j["vx_rmse"] = r.vx_rmse;
    j["vy_rmse"] = r.vy_rmse;
    j["yaw_rate_rmse"] = r.yaw_rate_rmse;
    j["distance"] = r.distance;
    j["pushes"] = nlohmann::json::array();
    for (const auto& p : r.pushes) {
      j["pushes"].push_back({{"t", p.t}, {"recovered", p.recovered}, {"recovery_steps", p.recovery_steps}});
    }
    j["realtime_factor"] = r.realtime_factor;
    j["control_us_mean"] = r.control_us_mean;
    j["control_us_max"] = r.control_us_max;
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return kExitOk;
    }
    std::cout << std::fixed << std::setprecision(3) << o->scenario << ": "
              << (r.fell ? "FELL (" + r.fall_reason + ")" : "no fall") << "\n"
              << "  sim time " << r.sim_time << " s, " << r.steps << " steps, distance " << r.distance << " m\n"
              << "  rmse vx " << r.vx_rmse << " m/s, vy " << r.vy_rmse << " m/s, yaw rate " << r.yaw_rate_rmse
              << " rad/s\n";
    for (const auto& p : r.pushes) {
      std::cout << "  push at " << p.t << " s: "
                << (p.recovered ? "recovered in " + std::to_string(p.recovery_steps) + " steps" : "not recovered")
                << "\n";
    }
    std::cout << "  real-time factor " << r.realtime_factor << ", control tick " << r.control_us_mean
              << " us mean, " << r.control_us_max << " us max\n";
    return kExitOk;
  };
}

RegisterCommand reg{"sim", "Simulate a walking scenario in MuJoCo", setupSim};

}  // namespace
}  // namespace hzdhlip::app
