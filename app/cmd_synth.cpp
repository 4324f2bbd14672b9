// hzdhlip synth-library: writes a SYNTHETIC gait library (H-LIP-built development stand-in,
// not HZD gaits; see src/hzdhlip/control/gait_synth.hpp) in the gait-library file format.
//
//   hzdhlip synth-library --out FILE [--vx-min -0.3] [--vx-max 0.6] [--vx-step 0.1]
//                         [--z0 0.58] [--period 0.25] [--width 0.16] [--clearance 0.06]
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "command.hpp"
#include "input_paths.hpp"
#include "robot_checks.hpp"
#include "hzdhlip/control/gait_synth.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupSynth(CLI::App& sub) {
  struct Opts {
    std::string out, robot;
    double vx_min = -0.3, vx_max = 0.6, vx_step = 0.1;
    control::SynthParams p;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("--out", o->out, "Output library (.yaml or .json)")->required();
  sub.add_option("--robot", o->robot, "Robot file (default: data/models/adam/robot.yaml)");
  sub.add_option("--vx-min", o->vx_min, "Slowest gait [m/s]")->capture_default_str();
  sub.add_option("--vx-max", o->vx_max, "Fastest gait [m/s]")->capture_default_str();
  sub.add_option("--vx-step", o->vx_step, "Speed step [m/s]")->capture_default_str();
  sub.add_option("--z0", o->p.z0, "COM height [m]")->capture_default_str();
  sub.add_option("--period", o->p.period, "Single-support duration T_S [s]")->capture_default_str();
  sub.add_option("--width", o->p.step_width, "Step width W [m]")->capture_default_str();
  sub.add_option("--clearance", o->p.clearance, "Swing-foot apex [m]")->capture_default_str();
  sub.add_option("--arm-swing", o->p.arm_swing, "Shoulder pitch per swing-foot x [rad/m]")->capture_default_str();
  return [o]() {
    requireInputFile("--robot", o->robot);
    requireOutputFile("--out", o->out);
    if (!(o->vx_step > 0) || !(o->vx_max >= o->vx_min)) {
      throw InputError("--vx-step: expected a positive step and --vx-max >= --vx-min");
    }
    const RobotConfig robot = loadRobotConfig(o->robot.empty() ? defaultRobotConfigPath() : std::filesystem::path(o->robot));
    const auto mj = loadMujocoModel(robot.model);
    // The robot check of the robot file and model (docs/robot-config.md), then what the
    // synthesis itself falls back to.
    RobotCheckInput in;
    in.robot = &robot;
    in.mj = mj.get();
    enforceChecks(checkRobot(in), CheckPaths{o->robot, "", "", "", ""});
    const dyn::Model model = dyn::buildModel(mj.get());
    const bool has_arm = std::any_of(model.coordinate_names.begin(), model.coordinate_names.end(), [&](const std::string& c) {
      return c.size() >= o->p.arm_joint.size() && c.compare(c.size() - o->p.arm_joint.size(), std::string::npos, o->p.arm_joint) == 0;
    });
    if (o->p.arm_swing != 0 && !has_arm) {
      spdlog::warn("no joint ends with '{}': the synthetic gaits have no arm counter-swing (--arm-swing {})",
                   o->p.arm_joint, o->p.arm_swing);
    }
    std::vector<double> vx;
    const int count = static_cast<int>(std::floor((o->vx_max - o->vx_min) / o->vx_step + 1e-9)) + 1;
    for (int i = 0; i < count; ++i) vx.push_back(std::round((o->vx_min + i * o->vx_step) * 1e9) / 1e9);
    spdlog::info("synthesising {} gaits (vx {} .. {} m/s)", vx.size(), vx.front(), vx.back());
    const GaitLibrary lib = control::synthesiseLibrary(model, robot, vx, o->p);
    saveGaitLibrary(lib, o->out);
    spdlog::info("wrote {}", o->out);
    return kExitOk;
  };
}

RegisterCommand synthCommand{"synth-library", "Write a synthetic (H-LIP) gait library, a stand-in for HZD gaits", setupSynth};

}  // namespace
}  // namespace hzdhlip::app
