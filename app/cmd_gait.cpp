// hzdhlip gait: one HLIP-consistent HZD gait by direct collocation with IPOPT.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "input_paths.hpp"
#include "robot_checks.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/solver.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupGait(CLI::App& sub) {
  struct Opts {
    double vx = 0;
    std::string robot, model, config, init, out;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  o->robot = defaultRobotConfigPath().string();
  o->config = hzd::defaultHzdConfigPath().string();
  sub.add_option("--vx", o->vx, "Forward speed [m/s]")->required();
  sub.add_option("--robot", o->robot, "Robot file (feet, mirror, standing posture)")->capture_default_str();
  sub.add_option("--model", o->model, "MuJoCo model (default: the robot file's)");
  sub.add_option("--config", o->config, "Optimiser options (YAML)")->capture_default_str();
  sub.add_option("--init", o->init, "Initial guess from a gait file (same model; resampled to the nodes)");
  sub.add_option("--out", o->out, "Gait file to write (.yaml or .json), only on success")->required();
  sub.add_flag("--json", o->json, "Print one JSON summary on stdout");
  return [o]() {
    // Every path and option is checked before the (long) solve.
    for (const auto& [opt, file] : {std::pair{"--config", o->config}, std::pair{"--robot", o->robot},
                                    std::pair{"--model", o->model}, std::pair{"--init", o->init}}) {
      requireInputFile(opt, file);
    }
    requireOutputFile("--out", o->out);
    const hzd::HzdConfig config = hzd::loadHzdConfig(o->config);
    hzd::checkIpoptOptions(config, o->config);
    checkOptimiserInputs({o->robot, o->model, "", "", o->config});  // the robot check (docs/robot-config.md)
    const hzd::Biped biped = hzd::loadBiped(o->robot, o->model);
    const hzd::GaitProblem problem(biped, config, o->vx);
    Gait init;
    hzd::SolveOptions so;
    if (!o->init.empty()) {
      init = loadGait(o->init);  // errors name the file
      try {
        hzd::checkInitGait(problem, init);
      } catch (const InputError& e) {
        throw InputError(o->init + ": " + e.what());
      }
      so.init_gait = &init;
    }
    // The output's extension is checked before the (long) solve.
    const auto ext = std::filesystem::path(o->out).extension().string();
    if (ext != ".yaml" && ext != ".yml" && ext != ".json") {
      throw InputError(o->out + ": unsupported file extension '" + ext + "' (expected .yaml, .yml or .json)");
    }
    if (config.print_progress) so.progress = hzd::stderrProgress();
    std::cerr << "hzdhlip gait: vx = " << o->vx << " m/s, " << problem.layout().size() << " variables, "
              << problem.rows() << " constraints\n";
    const hzd::GaitSolution s = hzd::solveGait(problem, so);
    if (s.success) saveGait(hzd::toGait(problem, s), o->out);

    if (o->json) {
      nlohmann::json j;
      j["status"] = s.status;
      j["ipopt_status"] = s.ipopt_status;
      j["iterations"] = s.iterations;
      j["coarse_iterations"] = s.coarse_iterations;
      j["seconds"] = s.seconds;
      j["coarse_seconds"] = s.coarse_seconds;
      j["cpu_seconds"] = s.cpu_seconds;
      j["eval_seconds"] = s.eval_seconds;
      j["eval_cpu_seconds"] = s.eval_cpu_seconds;
      j["constraint_violation"] = s.constraint_violation;
      j["violation_where"] = s.violation_where;
      j["cost"] = s.cost;
      j["posture_cost"] = s.posture_cost;
      j["vx"] = o->vx;
      j["variables"] = s.variables;
      j["constraints"] = s.constraints;
      j["jacobian_nonzeros"] = s.jacobian_nonzeros;
      j["hessian_nonzeros"] = s.hessian_nonzeros;
      j["out"] = s.success ? nlohmann::json(o->out) : nlohmann::json(nullptr);
      std::cout << j.dump(2) << "\n";
    }
    std::cerr << "hzdhlip gait: " << s.status << " (IPOPT " << s.ipopt_status << ") after " << s.iterations
              << " iterations, " << std::fixed << std::setprecision(1) << s.seconds << " s (evaluations "
              << s.eval_seconds << " s); violation " << std::scientific << std::setprecision(2)
              << s.constraint_violation << " at " << s.violation_where << ", cost " << s.cost << "\n";
    if (!s.success) {
      std::cerr << "hzdhlip: failed: the gait at vx = " << o->vx << " m/s did not solve (" << s.status
                << "); " << o->out << " was not written\n";
      return kExitFailure;
    }
    std::cerr << "hzdhlip gait: wrote " << o->out << "\n";
    return kExitOk;
  };
}

RegisterCommand gaitCommand{"gait", "Optimise one HLIP-consistent HZD gait (direct collocation, IPOPT)", setupGait};

}  // namespace
}  // namespace hzdhlip::app
