// The tools' robot check (robot_checks.hpp): files resolved and labelled, checkRobot, and the
// checks of defaults, optimiser options and optimiser outputs.
#include "robot_checks.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::app {
namespace fs = std::filesystem;
namespace {

bool samePath(const fs::path& a, const fs::path& b) {
  std::error_code e1, e2;
  return fs::weakly_canonical(a, e1) == fs::weakly_canonical(b, e2);
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Which files a run uses and how findings name them.
struct Resolved {
  fs::path robot, model, controller, library, config;
  std::string robot_label, model_label, controller_label, library_label, config_label;
  bool adam = false;                    // the robot file is the bundled ADAM's
  bool default_controller = false;      // ADAM's controller settings, by default
  bool default_config = false;          // ADAM's optimiser options, by default
};

// A file the option gives, else the robot file's `key:`, else ADAM's; true for ADAM's.
bool pick(const std::string& given, const fs::path& from_robot, const fs::path& adam, const std::string& key,
          const std::string& adam_name, fs::path& file, std::string& label) {
  if (!given.empty()) {
    file = given;
    label = given;
    return false;
  }
  if (!from_robot.empty()) {
    file = from_robot.lexically_normal();
    label = file.string() + " (the robot file's " + key + ":)";
    return false;
  }
  file = adam;
  label = file.string() + " (" + adam_name + ": the robot file names no " + key + ":)";
  return true;
}

Resolved resolve(const CheckPaths& p, const RobotConfig* robot) {
  Resolved r;
  const bool robot_given = !p.robot.empty() && !samePath(p.robot, defaultRobotConfigPath());
  r.robot = (p.robot.empty() ? defaultRobotConfigPath() : fs::path(p.robot)).lexically_normal();
  r.adam = !robot_given;
  r.robot_label = r.robot.string() + (robot_given ? "" : " (the default ADAM robot file: no --robot given)");
  if (!robot) return r;
  r.model = (p.model.empty() ? robot->model : fs::path(p.model)).lexically_normal();
  r.model_label = r.model.string() + (!p.model.empty() ? "" : r.adam ? " (the default ADAM model: no --robot given)" : "");
  r.default_controller = pick(p.controller, robot->controller, control::defaultControllerConfigPath(), "controller",
                              "ADAM's default controller settings", r.controller, r.controller_label);
  pick(p.library, robot->library, sim::defaultLibraryPath(), "library", "ADAM's default gait library", r.library,
       r.library_label);
  r.config = p.config.empty() ? hzd::defaultHzdConfigPath() : fs::path(p.config);
  r.default_config = p.config.empty() || samePath(p.config, hzd::defaultHzdConfigPath());
  r.config_label = r.config.string() + (r.default_config ? " (ADAM's optimiser options)" : "");
  return r;
}

Finding fileError(const std::string& check, const std::string& label, const std::string& what, const std::string& fix) {
  return Finding{Severity::Error, check, label, what, fix};
}

// ADAM's controller settings for another robot: a warning that says so.
void checkControllerDefault(const Resolved& r, std::vector<Finding>& out) {
  if (r.adam || !r.default_controller) return;
  out.push_back({Severity::Warning, "defaults", r.robot_label,
                 "no controller settings for this robot: the controller runs with ADAM's " + r.controller.string() +
                     " (the robot file has no controller: and no --controller was given)",
                 "write the robot's controller file (gains keyed by its joint names; docs/controller.md) and name it "
                 "in the robot file: controller: FILE"});
}

// The optimiser's options against the robot: ADAM's defaults, a torque cap below the
// model's bounds, a step width or COM height far from the robot's standing posture.
void checkOptimiserOptions(const Resolved& r, const hzd::HzdConfig& hc, const dyn::Model& model,
                           const RobotConfig& robot, std::vector<Finding>& out) {
  if (!r.adam && r.default_config) {
    out.push_back({Severity::Warning, "defaults", r.config_label,
                   "the optimiser runs with ADAM's options (step_width " + num(hc.step_width) + " m, z0 " + num(hc.z0) +
                       " m, torque_limit " + num(hc.torque_limit) + " N m) for another robot",
                   "copy data/hzd/default.yaml, set step_width, z0 and torque_limit for the robot, and pass it with --config"});
  }
  std::vector<std::string> capped;
  for (int a = 0; a < model.nu; ++a) {
    if (model.torque_limit[a] > hc.torque_limit * (1 + 1e-9)) capped.push_back(model.actuator_names[a]);
  }
  if (!capped.empty()) {
    out.push_back({Severity::Warning, "config", r.config_label,
                   "torque_limit " + num(hc.torque_limit) + " N m caps " + std::to_string(capped.size()) +
                       " actuators below their bound in the model (e.g. '" + capped.front() + "': " +
                       num(model.torque_limit[model.actuator(capped.front())]) + " N m)",
                   "set torque_limit to the robot's torque bound (or above it: the model's ctrlrange then applies)"});
  }
  // The standing posture's feet and COM, against the gait's step width and COM height.
  Eigen::VectorXd q;
  try {
    q = standingPosture(model, robot);
  } catch (const InputError&) {
    return;  // the standing check names it
  }
  dyn::Data<double> d(model);
  dyn::forwardKinematics(model, d, q);
  const Eigen::Vector3d pl = dyn::framePosition(d, model.site(robot.foot(Side::Left).site));
  const Eigen::Vector3d pr = dyn::framePosition(d, model.site(robot.foot(Side::Right).site));
  const double width = std::abs(pl.y() - pr.y());
  const double com_z = dyn::comPosition(model, d).z() - 0.5 * (pl.z() + pr.z());
  if (width > 0 && (hc.step_width > 2 * width || hc.step_width < 0.5 * width)) {
    out.push_back({Severity::Warning, "config", r.config_label,
                   "step_width " + num(hc.step_width) + " m is far from the standing posture's foot distance " + num(width) + " m",
                   "set step_width near the robot's natural foot distance"});
  }
  if (com_z > 0 && std::abs(hc.z0 - com_z) > 0.25 * com_z) {
    out.push_back({Severity::Warning, "config", r.config_label,
                   "z0 " + num(hc.z0) + " m is far from the standing posture's COM height " + num(com_z) + " m",
                   "set z0 a little below the standing COM height (ADAM: 0.60 m, standing 0.62 m)"});
  }
}

// The optimiser's outputs (hzd/robot.hpp) number the actuators: hzd::loadBiped decides.
int checkOutputs(const Resolved& r, const dyn::Model& model, const RobotConfig& robot,
                 std::vector<Finding>& out) {
  try {
    return hzd::loadBiped(r.robot, r.model).outputs();
  } catch (const InputError& e) {
    const LegStructure legs = legStructure(model, robot);
    std::string what = e.what();
    const std::string prefix = r.model.string() + ": ";  // the finding names the file already
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    out.push_back({Severity::Error, "outputs", r.model_label, what,
                   "the gait optimiser's outputs (COM height, torso roll and pitch, swing foot x/y/z; with legs of "
                   "four joints also the torso's yaw and the swing hip's first joint; every actuated joint outside "
                   "the legs) match the actuators for legs of three or four actuated joints (this model: " +
                       std::to_string(legs.actuated[0]) + " left, " + std::to_string(legs.actuated[1]) +
                       " right); other legs are not supported by the optimiser"});
    return -1;
  }
}

// Errors in the robot file or the model (the optimiser's checks need neither the controller
// settings nor the library).
bool robotErrors(const std::vector<Finding>& f) {
  for (const auto& x : f) if (x.error() && x.check != "gains" && x.check != "library") return true;
  return false;
}

}  // namespace

CheckReport runChecks(const CheckPaths& paths, CheckScope scope) {
  CheckReport rep;
  auto& out = rep.findings;
  // The robot file and its model: without them nothing else can be checked.
  Resolved r = resolve(paths, nullptr);
  rep.robot = r.robot_label;
  RobotConfig robot;
  try {
    robot = loadRobotConfig(r.robot);
  } catch (const InputError& e) {
    out.push_back(fileError("robot", r.robot_label, e.what(), "fix the robot file (keys: docs/robot-config.md)"));
    return rep;
  }
  r = resolve(paths, &robot);
  rep.model = r.model_label;
  MjModelPtr mj;
  try {
    mj = loadMujocoModel(r.model);
  } catch (const InputError& e) {
    out.push_back(fileError("model", r.model_label, e.what(), "give a MuJoCo scene (MJCF) that MuJoCo 2.2 loads"));
    return rep;
  }
  RobotCheckInput in;
  in.robot = &robot;
  in.mj = mj.get();
  in.robot_label = r.robot_label;
  in.model_label = r.model_label;
  in.controller_label = r.controller_label;
  in.library_label = r.library_label;
  // The controller's files, when the scope runs the controller.
  std::optional<control::ControllerConfig> controller;
  std::optional<GaitLibrary> library;
  if (scope != CheckScope::Optimiser) {
    rep.controller = r.controller_label;
    rep.library = r.library_label;
    try {
      controller = control::loadControllerConfig(r.controller);
      in.controller = &*controller;
    } catch (const InputError& e) {
      out.push_back(fileError("gains", r.controller_label, e.what(), "fix the controller file (keys: docs/controller.md)"));
    }
    try {
      library = loadGaitLibrary(r.library);
      in.library = &*library;
    } catch (const InputError& e) {
      out.push_back(fileError("library", r.library_label, e.what(), "give a gait library made by hzdhlip library"));
    }
    checkControllerDefault(r, out);
  }
  const std::vector<Finding> found = checkRobot(in);
  out.insert(out.end(), found.begin(), found.end());
  if (scope == CheckScope::Controller || robotErrors(out)) return rep;
  // The optimiser's options and outputs.
  const dyn::Model model = dyn::buildModel(mj.get());
  rep.config = r.config_label;
  try {
    const hzd::HzdConfig hc = hzd::loadHzdConfig(r.config);
    checkOptimiserOptions(r, hc, model, robot, out);
  } catch (const InputError& e) {
    out.push_back(fileError("config", r.config_label, e.what(), "fix the optimiser options (keys: docs/hzd.md)"));
  }
  if (scope == CheckScope::All) rep.outputs = checkOutputs(r, model, robot, out);
  return rep;
}

std::vector<Finding> checkSetup(const sim::SimSetup& setup, const CheckPaths& paths) {
  const Resolved r = resolve(paths, &setup.robot);
  RobotCheckInput in;
  in.robot = &setup.robot;
  in.mj = setup.mj.get();
  in.robot_label = r.robot_label;
  in.model_label = r.model_label;
  in.controller_label = r.controller_label;
  in.library_label = r.library_label;
  in.controller = &setup.controller;
  in.library = &setup.library;
  std::vector<Finding> out;
  checkControllerDefault(r, out);
  const std::vector<Finding> found = checkRobot(in);
  out.insert(out.end(), found.begin(), found.end());
  return out;
}

void enforceChecks(const std::vector<Finding>& findings, const CheckPaths& paths) {
  std::vector<const Finding*> errors;
  for (const auto& f : findings) if (f.error()) errors.push_back(&f);
  if (errors.empty()) {
    for (const auto& f : findings) std::cerr << "hzdhlip: warning: " << f.text() << "\n";
    return;
  }
  // One line: the first error, and where to see all of them.
  std::string more;
  if (errors.size() > 1) {
    std::string args;
    for (const auto& [opt, file] : {std::pair{"--robot", paths.robot}, std::pair{"--model", paths.model},
                                    std::pair{"--controller", paths.controller}, std::pair{"--library", paths.library}}) {
      if (!file.empty()) args += std::string(" ") + opt + " " + file;
    }
    more = "; and " + std::to_string(errors.size() - 1) + " more error" + (errors.size() > 2 ? "s" : "") +
           ": hzdhlip check" + args + " lists them";
  }
  throw InputError(errors.front()->text() + more);
}

void checkOptimiserInputs(const CheckPaths& paths) { enforceChecks(runChecks(paths, CheckScope::Optimiser).findings, paths); }

}  // namespace hzdhlip::app
