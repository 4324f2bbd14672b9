// hzdhlip library: a gait library over a range of speeds, each gait warm-started from
// its neighbour; written only when every speed solved. With --init LIBRARY, an existing
// library is extended: its gaits are kept and warm-start the new speeds. With --slurm DIR,
// Slurm jobs that solve the positive and negative branches in parallel and merge them
// (`hzdhlip library merge`; docs/cluster.md).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "input_paths.hpp"
#include "robot_checks.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/library.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/solver.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/error.hpp"
#include "library_parts.hpp"
#include "hzdhlip/util/progress.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupLibrary(CLI::App& sub) {
  struct Opts {
    std::string vx, robot, model, config, init, out;
    bool json = false;
    LibrarySlurmOptions slurm;
  };
  auto o = std::make_shared<Opts>();
  o->robot = defaultRobotConfigPath().string();
  o->config = hzd::defaultHzdConfigPath().string();
  sub.add_option("--vx", o->vx, "Speeds MIN:STEP:MAX [m/s] (or one speed)");
  sub.add_option("--robot", o->robot, "Robot file (feet, mirror, standing posture)")->capture_default_str();
  sub.add_option("--model", o->model, "MuJoCo model (default: the robot file's)");
  sub.add_option("--config", o->config, "Optimiser options (YAML)")->capture_default_str();
  sub.add_option("--init", o->init,
                 "Existing library to extend: its gaits are kept in --out (speeds already in it are not solved "
                 "again) and the new speeds are warm-started from the nearest gait; --out may be the same file");
  sub.add_option("--out", o->out, "Library file to write (.yaml or .json), only when all speeds solve");
  sub.add_flag("--json", o->json, "Print one JSON summary on stdout");
  addLibrarySlurmOptions(sub, o->slurm);
  const auto merge = addLibraryMergeCommand(sub);
  return [o, merge]() {
    if (merge.parsed()) return merge.run();
    if (o->vx.empty() || o->out.empty()) throw InputError("library: --vx and --out are required");
    // Every path and option is checked before the (long) solves.
    for (const auto& [opt, file] : {std::pair{"--config", o->config}, std::pair{"--robot", o->robot},
                                    std::pair{"--model", o->model}, std::pair{"--init", o->init}}) {
      requireInputFile(opt, file);
    }
    requireOutputFile("--out", o->out);
    if (!o->slurm.dir.empty()) {
      return writeLibrarySlurm(o->slurm, LibraryArgs{o->vx, o->robot, o->model, o->config, o->init, o->out}, o->json);
    }
    const auto speeds = hzd::parseSpeedRange(o->vx);
    const hzd::HzdConfig config = hzd::loadHzdConfig(o->config);
    hzd::checkIpoptOptions(config, o->config);
    checkOptimiserInputs({o->robot, o->model, "", "", o->config});  // the robot check (docs/robot-config.md)
    const hzd::Biped biped = hzd::loadBiped(o->robot, o->model);
    const auto ext = std::filesystem::path(o->out).extension().string();
    if (ext != ".yaml" && ext != ".yml" && ext != ".json") {
      throw InputError(o->out + ": unsupported file extension '" + ext + "' (expected .yaml, .yml or .json)");
    }
    const ProgressBar bar(20);
    std::string current;
    int done_count = 0, total_count = static_cast<int>(speeds.size());
    auto progress = [&](int done, int total, const hzd::LibraryEntry& e, bool finished) {
      char buf[256];
      done_count = done;
      total_count = total;
      if (!finished) {
        if (e.warm_started) {
          std::snprintf(buf, sizeof(buf), "vx = %+.3f m/s (warm from %+.3f)", e.vx, e.warm_vx);
        } else {
          std::snprintf(buf, sizeof(buf), "vx = %+.3f m/s (cold)", e.vx);
        }
        current = buf;
        bar.draw(done, total, current);
        return;
      }
      std::snprintf(buf, sizeof(buf), "vx = %+.3f m/s: %s, %d iterations, %.1f s, violation %.1e%s", e.vx,
                    e.solution.status.c_str(), e.solution.iterations, e.solution.seconds,
                    e.solution.constraint_violation, e.retried_cold ? " (cold retry)" : "");
      bar.line(done, total, buf);
    };
    auto iteration = [&](const hzd::IterationInfo& it) {
      if (it.iteration % 10 == 0) {
        char buf[256];
        std::snprintf(buf, sizeof(buf), "%s  iter %d  obj %.4e  inf_pr %.1e", current.c_str(), it.iteration,
                      it.objective, it.inf_pr);
        bar.draw(done_count, total_count, buf);
      }
      return true;
    };
    hzd::LibraryResult r;
    if (o->init.empty()) {
      r = hzd::buildLibrary(biped, config, speeds, progress, iteration);
    } else {
      const GaitLibrary existing = loadGaitLibrary(o->init);  // errors name the file
      try {
        r = hzd::extendLibrary(biped, config, existing, speeds, progress, iteration);
      } catch (const InputError& e) {
        throw InputError(o->init + ": " + e.what());
      }
      if (!r.kept.empty()) {
        std::cerr << "hzdhlip library: " << r.kept.size() << " of " << speeds.size() << " speeds already in "
                  << o->init << ", kept as they are\n";
      }
    }
    if (r.success()) saveGaitLibrary(r.library, o->out);

    if (o->json) {
      nlohmann::json j;
      j["status"] = r.success() ? "solved" : "failed";
      j["failed"] = r.failed;
      nlohmann::json gaits = nlohmann::json::array();
      double seconds = 0, cpu_seconds = 0;
      for (const auto& e : r.entries) {
        seconds += e.solution.seconds;
        cpu_seconds += e.solution.cpu_seconds;
        gaits.push_back({{"vx", e.vx},
                         {"status", e.solution.status},
                         {"ipopt_status", e.solution.ipopt_status},
                         {"iterations", e.solution.iterations},
                         {"coarse_iterations", e.solution.coarse_iterations},
                         {"seconds", e.solution.seconds},
                         {"coarse_seconds", e.solution.coarse_seconds},
                         {"eval_seconds", e.solution.eval_seconds},
                         {"cpu_seconds", e.solution.cpu_seconds},
                         {"eval_cpu_seconds", e.solution.eval_cpu_seconds},
                         {"constraint_violation", e.solution.constraint_violation},
                         {"cost", e.solution.cost},
                         {"posture_cost", e.solution.posture_cost},
                         {"warm_started", e.warm_started},
                         {"warm_from", e.warm_started ? nlohmann::json(e.warm_vx) : nlohmann::json(nullptr)},
                         {"retried_cold", e.retried_cold}});
      }
      j["gaits"] = gaits;
      j["seconds"] = seconds;          // all solves, wall
      j["cpu_seconds"] = cpu_seconds;  // all solves, CPU of the process
      j["kept"] = r.kept;
      j["library_gaits"] = r.success() ? static_cast<int>(r.library.gaits.size()) : 0;
      j["out"] = r.success() ? nlohmann::json(o->out) : nlohmann::json(nullptr);
      std::cout << j.dump(2) << "\n";
    }
    if (!r.success()) {
      std::cerr << "hzdhlip: failed: " << r.failed.size() << " of " << r.entries.size() << " speeds did not solve:";
      for (double v : r.failed) std::cerr << " " << v;
      std::cerr << " m/s; " << o->out << " was not written" << (o->init == o->out ? " (left as it was)" : "") << "\n";
      return kExitFailure;
    }
    std::cerr << "hzdhlip library: wrote " << r.library.gaits.size() << " gaits to " << o->out << "\n";
    return kExitOk;
  };
}

RegisterCommand libraryCommand{"library", "Optimise a gait library over a speed range (warm-started)", setupLibrary};

}  // namespace
}  // namespace hzdhlip::app
