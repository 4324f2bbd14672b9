// Embedding the hzdhlip controller in your own control loop.
//
// The controller is a library component: construct it once (all memory is allocated then),
// and call update() every tick with the time, the robot's state and the velocity command; it
// returns the joint torques. Here the "robot" is a plain MuJoCo simulation written out by
// hand — on hardware, fill RobotState from your estimator and send the torques to the drives.
//
//   build/examples/embed_controller [seconds]
#include <cstdio>
#include <cstdlib>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/sim/start.hpp"

int main(int argc, char** argv) {
  using namespace hzdhlip;
  const double duration = argc > 1 ? std::atof(argv[1]) : 5.0;
  try {
    // The robot (MuJoCo model + robot file), the gait library and the controller settings.
    const RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
    MjModelPtr m = loadMujocoModel(robot.model);
    MjDataPtr d = makeData(m.get());
    const dyn::Model model = dyn::buildModel(m.get());
    const GaitLibrary library = loadGaitLibrary(sim::defaultLibraryPath());
    const control::ControllerConfig config = control::loadControllerConfig(control::defaultControllerConfigPath());
    control::Controller controller(model, robot, library, config);

    // Stand the robot up with its COM above its feet, and start the controller from there.
    sim::startStanding(m.get(), d.get(), model, robot, library.gaits.front().z0);
    control::RobotState state;
    state.q.resize(model.n);
    state.qd.resize(model.n);
    Eigen::VectorXd torque(model.nu);
    auto readState = [&] {
      state.t = d->time;
      dyn::fromMujoco(model, d->qpos, d->qvel, state.q, state.qd);
    };
    readState();
    controller.reset(state);

    // The loop: 1 kHz control, walking forward at 0.3 m/s after one second.
    control::Command command;
    while (d->time < duration) {
      command.vx = d->time > 1.0 ? 0.3 : 0.0;
      readState();
      controller.update(state, command, torque);  // no allocation here
      for (int a = 0; a < model.nu; ++a) d->ctrl[a] = torque[a];
      mj_step(m.get(), d.get());
      if (d->xpos[3 * mj_name2id(m.get(), mjOBJ_BODY, robot.torso_body.c_str()) + 2] < 0.35) {
        std::printf("fell at t = %.2f s\n", d->time);
        return 1;
      }
    }
    const auto& st = controller.status();
    std::printf("walked %.2f s: %d steps, torso at x = %.2f m, last step lengths (%.3f, %.3f) m\n", d->time,
                st.steps, d->qpos[0], st.step.x(), st.step.y());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed_controller: %s\n", e.what());
    return 2;
  }
}
