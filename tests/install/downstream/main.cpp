// Embedding the installed hzdhlip controller (hzdhlip::core only) in a hand-written MuJoCo
// loop on the installed ADAM data: start on the walking-in-place gait's orbit, walk at
// 0.3 m/s after 1 s, 1 kHz control. Prints one JSON line: {"t", "steps", "x", "fell"}; exit 1 on a fall.
//
//   walk_core [seconds]     (default 3)
#include <cstdio>
#include <cstdlib>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/util/files.hpp"
#include "hzdhlip/version.hpp"

int main(int argc, char** argv) {
  using namespace hzdhlip;
  const double duration = argc > 1 ? std::atof(argv[1]) : 3.0;
  try {
    // The bundled data is found relative to the installed library (or $HZDHLIP_DATA).
    const RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
    MjModelPtr m = loadMujocoModel(robot.model);
    MjDataPtr d = makeData(m.get());
    const dyn::Model model = dyn::buildModel(m.get());
    const GaitLibrary library = loadGaitLibrary(dataDir() / "gaits" / "adam_library.yaml");
    const control::ControllerConfig config = control::loadControllerConfig(control::defaultControllerConfigPath());
    control::Controller controller(model, robot, library, config);
    std::fprintf(stderr, "hzdhlip %s, data in %s\n", HZDHLIP_VERSION, dataDir().c_str());

    // Start on the periodic orbit of the walking-in-place gait: its first node, just after
    // touchdown (coordinates relative to the stance foot, which is on the floor).
    const Gait in_place = interpolate(library, 0.0);
    {
      const Eigen::VectorXd q0 = in_place.q.row(0).transpose(), qd0 = in_place.qd.row(0).transpose();
      dyn::toMujoco(model, q0, qd0, d->qpos, d->qvel);
      mj_forward(m.get(), d.get());
    }
    const int torso = mj_name2id(m.get(), mjOBJ_BODY, robot.torso_body.c_str());

    control::RobotState state;
    state.q.resize(model.n);
    state.qd.resize(model.n);
    Eigen::VectorXd torque(model.nu);
    control::Command command;
    bool fell = false;
    for (bool first = true; d->time < duration - 1e-9; first = false) {
      state.t = d->time;
      dyn::fromMujoco(model, d->qpos, d->qvel, state.q, state.qd);
      if (first) controller.reset(state);
      command.vx = d->time > 1.0 ? 0.3 : 0.0;
      controller.update(state, command, torque);
      for (int a = 0; a < model.nu; ++a) d->ctrl[a] = torque[a];
      mj_step(m.get(), d.get());
      if (d->xpos[3 * torso + 2] < 0.35) {
        fell = true;
        break;
      }
    }
    std::printf("{\"t\": %.17g, \"steps\": %d, \"x\": %.17g, \"fell\": %s}\n", d->time, controller.status().steps,
                d->qpos[0], fell ? "true" : "false");
    return fell ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_core: %s\n", e.what());
    return 2;
  }
}
