// hzdhlip view: the interactive viewer (MuJoCo's rendering in a GLFW window) with the
// walking controller in the loop.
//
//   hzdhlip view [SCENARIO] [--library FILE] [--model FILE] [--robot FILE] [--controller FILE]
//                [--width W] [--height H] [--duration S] [--paused] [--json]
//                [--stand [--no-harness]]
//
// The robot walks under control::Controller exactly as in `hzdhlip sim`: every physics step
// (mj_step at the model's timestep) the controller gets the state from mjData
// (dyn::fromMujoco, foot contacts from d->contact for the robot file's foot geoms) at the
// scenario's control rate (default 1 kHz, torques held in between) and writes d->ctrl. It
// starts from the simulator's start (sim::startStanding: the stand keyframe lowered onto the
// floor, COM above the feet's midpoint at the library's z0 by the task-space IK), and R
// resets to it.
// With a SCENARIO its command table drives the robot until the first command key; then the
// keys do, starting from the command of that moment. The robot walks in the scenario's world
// as in `hzdhlip sim` (sim::scenarioModel, sim::ScenarioPushes): on its terrain, with its
// model mismatch (including the actuator delay), and its pushes act at their times (after R
// again from t = 0); P adds the viewer's own push on top. The loop is sim::ClosedLoop, the
// one `hzdhlip sim` runs (with the scenario's estimator too).
//
// Keys and mouse: see src/hzdhlip/viz/viewer.hpp (arrows vx/vy, Q/E yaw rate, P push,
// space pause, R reset, Esc quit). The overlay shows the command, the measured torso
// velocity, the stance foot, the gait speed and the H-LIP step lengths (ctl.status().step,
// with the nominal ℓ_H), and a fall (a non-foot geom on the floor or the torso below the
// scenario's fall_height) until R.
//
// --stand: no controller; the model's "stand" keyframe held by joint PD, the torso in a soft
// harness unless --no-harness (for a robot without a gait library yet). --duration S quits
// at S s of simulated time (exactly: the last physics step ends there); --json then prints
// {sim_time, steps, fell, model_mass [kg], torso [x, y, z], torso_velocity [vx, vy, vz] (world frame),
// pushes_applied, push_impulse [N s], terrain {type, geoms}} on stdout. Without a display it prints "no display: run under xvfb-run" and exits with code 2.
#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command.hpp"
#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/sim/closed_loop.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/sim/start.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/viz/render.hpp"
#include "hzdhlip/viz/viewer.hpp"
#include "setup_options.hpp"

namespace hzdhlip::app {
namespace {

struct ViewOpts {
  std::string scenario;
  SetupOptions setup;
  int width = 1280, height = 800;
  double duration = 0;
  bool stand = false;
  bool no_harness = false;
  bool paused = false;
  bool json = false;
};

std::string fmt3(const char* format, double a, double b = 0, double c = 0, double e = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b, c, e);
  return buf;
}

// The viewer's loop: sim::ClosedLoop (the same closed loop as `hzdhlip sim`) stepped one
// physics step per call, a control tick every substeps() of them, with the viewer's key push
// on top of the scenario's pushes.
struct WalkingLoop {
  std::shared_ptr<const sim::SimSetup> setup;
  std::optional<sim::Scenario> scenario;
  sim::ClosedLoop loop;
  long tick = 0;   // physics steps since reset
  bool keys_used = false;  // the keys drive the command (no longer the scenario's table)
  // The viewer's key push (P), on top of the scenario's.
  double push_duration = 0.1;
  Eigen::Vector3d key_force = Eigen::Vector3d::Zero();
  double key_push_until = -1;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();    // acting during this control tick [N]
  bool scenario_pushing = false;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // ∫ force dt since reset [N s]
  int last_push = -1, pushes_applied = 0;             // scenario pushes started since reset

  WalkingLoop(std::shared_ptr<const sim::SimSetup> s, std::optional<sim::Scenario> sc)
      : setup(std::move(s)), scenario(std::move(sc)), loop(*setup, scenario ? *scenario : viewScenario()) {}

  // Without a scenario: flat ground, no pushes, the true state, 1 kHz control.
  static sim::Scenario viewScenario() {
    sim::Scenario sc;
    sc.name = "view";
    return sc;
  }
  const mjModel* world() const { return loop.model(); }
  std::string terrainType() const { return scenario ? terrainTypeName(scenario->terrain_spec.type) : "flat"; }
  bool fell() const { return loop.fell(); }
  const control::ControllerStatus& status() const { return loop.status(); }

  void reset(const mjModel* m, mjData* d) {
    mj_resetData(m, d);
    loop.reset(d);
    key_push_until = -1;
    force.setZero();
    scenario_pushing = false;
    impulse.setZero();
    last_push = -1;
    pushes_applied = 0;
    tick = 0;
  }

  void keyPush(const mjData* d, const std::array<double, 3>& f) {
    key_force = Eigen::Vector3d(f[0], f[1], f[2]);
    key_push_until = d->time + push_duration;
  }

  // One physics step; every substeps() steps a control tick (torques through the actuator
  // delay, the scenario's pushes acting at the tick's time, held over the tick).
  void step(const mjModel* m, mjData* d, const viz::ViewerCommand& c) {
    if (tick % loop.substeps() == 0) {
      loop.control(d, control::Command{c.vx, c.vy, c.yaw_rate});
      force = loop.pushForce();
      const int active = loop.activePush();
      if (active >= 0 && active != last_push) ++pushes_applied;
      last_push = active;
      scenario_pushing = active >= 0;
      if (d->time < key_push_until - 1e-9) {
        const int torso = loop.torso();
        for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * torso + k] += key_force[k];
        force += key_force;
      }
    }
    loop.physics(d, 1);
    impulse += force * m->opt.timestep;
    ++tick;
  }

  viz::OverlayLines overlay() const {
    const control::ControllerStatus& st = status();
    viz::OverlayLines lines;
    lines.emplace_back("stance, steps", std::string(sideName(st.stance)) + ", " + std::to_string(st.steps) +
                                            fmt3("  (gait vx %+.2f m/s)", st.gait_vx) +
                                            (st.command_clamped ? "  clamped to the library" : ""));
    lines.emplace_back("H-LIP step x y", fmt3("%+.3f m  %+.3f m", st.step.x(), st.step.y()));
    lines.emplace_back("nominal step x y", fmt3("%+.3f m  %+.3f m", st.step_nominal.x(), st.step_nominal.y()));
    lines.emplace_back("COM vel. (H-LIP)", fmt3("%+.2f m/s  %+.2f m/s", st.com_vel.x(), st.com_vel.y()));
    if (force.squaredNorm() > 0) {
      lines.emplace_back("push", fmt3("%+.0f %+.0f %+.0f N", force.x(), force.y(), force.z()) +
                                     (scenario_pushing ? "  (scenario)" : "  (key)"));
    }
    if (scenario) {
      const int geoms = sim::terrainGeomCount(*setup, world());
      std::string world_line = terrainType() + " terrain" + (geoms > 0 ? " (" + std::to_string(geoms) + " geoms)" : "");
      if (scenario->mismatch.any()) world_line += ", model mismatch";
      if (!scenario->pushes.empty()) world_line += ", " + std::to_string(scenario->pushes.size()) + " pushes";
      lines.emplace_back("scenario world", world_line);
    }
    if (st.safe_stop) lines.emplace_back("SAFE STOP", "non-finite state: press R");
    if (fell()) lines.emplace_back("FELL", loop.fallReason() + ": press R");
    return lines;
  }
};

viz::ViewerCallbacks walkingCallbacks(const std::shared_ptr<WalkingLoop>& loop) {
  viz::ViewerCallbacks cb;
  cb.reset = [loop](const mjModel* m, mjData* d) { loop->reset(m, d); };
  cb.step = [loop](const mjModel* m, mjData* d, const viz::ViewerCommand& c) { loop->step(m, d, c); };
  cb.push = [loop](const mjModel*, mjData* d, const std::array<double, 3>& f) { loop->keyPush(d, f); };
  cb.overlay = [loop](const mjModel*, const mjData*) {
    viz::OverlayLines lines = loop->overlay();
    if (loop->scenario) {
      lines.insert(lines.begin(), {"command from", loop->keys_used ? std::string("keys")
                                                                   : "scenario " + std::filesystem::path(loop->scenario->name).filename().string() +
                                                                         " (until a key)"});
    }
    return lines;
  };
  if (loop->scenario) {
    // The scenario's table until the first command key.
    cb.command = [loop](const mjModel*, const mjData* d, const viz::ViewerCommand& keys, bool keys_used) {
      loop->keys_used = keys_used;
      if (keys_used) return keys;
      const control::Command c = loop->scenario->commandAt(d->time);
      return viz::ViewerCommand{c.vx, c.vy, c.yaw_rate};
    };
  }
  return cb;
}

RunFn setupView(CLI::App& sub) {
  auto o = std::make_shared<ViewOpts>();
  sub.add_option("scenario", o->scenario, "Scenario file (YAML): its command table until a key is pressed")
      ->check(CLI::ExistingFile);
  addSetupOptions(sub, o->setup);
  sub.add_option("--width", o->width, "Window width [px]")->capture_default_str();
  sub.add_option("--height", o->height, "Window height [px]")->capture_default_str();
  sub.add_option("--duration", o->duration, "Quit at this simulation time [s] (0: when closed)")
      ->capture_default_str();
  sub.add_flag("--stand", o->stand, "No controller: hold the stand keyframe by joint PD (torso in a harness)");
  sub.add_flag("--no-harness", o->no_harness, "With --stand: do not hold the torso (the robot falls over)");
  sub.add_flag("--paused", o->paused, "Start paused");
  sub.add_flag("--json", o->json,
               "At the end print {sim_time, steps, fell, model_mass, torso, torso_velocity, pushes_applied, "
               "push_impulse, terrain} on stdout");
  return [o]() {
    if (o->width < 64 || o->height < 64) {
      throw InputError("--width/--height: expected at least 64 px, got " + std::to_string(o->width) +
                       " x " + std::to_string(o->height));
    }
    if (!(o->duration >= 0)) throw InputError("--duration: expected a time >= 0 s");
    if (o->no_harness) o->stand = true;
    // The display first, so that a headless machine fails fast and clearly.
    viz::ensureDisplay();

    viz::ViewerOptions vo;
    vo.width = o->width;
    vo.height = o->height;
    vo.max_time = o->duration;
    vo.start_paused = o->paused;
    std::shared_ptr<WalkingLoop> loop;
    MjModelPtr stand_model;
    const mjModel* m = nullptr;
    viz::ViewerCallbacks cb;
    if (o->stand) {
      stand_model = loadMujocoModel(o->setup.model.empty() ? defaultModelPath() : std::filesystem::path(o->setup.model));
      m = stand_model.get();
      viz::StandingOptions stand;
      stand.harness = !o->no_harness;
      cb = viz::standingCallbacks(m, stand);
      vo.title = "hzdhlip view (standing): " +
                 std::filesystem::path(o->setup.model.empty() ? defaultModelPath().string() : o->setup.model)
                     .filename()
                     .string();
    } else {
      std::optional<sim::Scenario> sc;
      if (!o->scenario.empty()) sc = sim::loadScenario(o->scenario);
      auto setup = std::make_shared<const sim::SimSetup>(loadSetup(o->setup));
      if (setup->library.gaits.empty()) throw InputError("view: the gait library has no gaits");
      loop = std::make_shared<WalkingLoop>(setup, std::move(sc));
      loop->push_duration = vo.push_duration;
      m = loop->world();
      cb = walkingCallbacks(loop);
      vo.torso_body = setup->robot.torso_body;
      const double lo = setup->library.gaits.front().vx, hi = setup->library.gaits.back().vx;
      vo.vx_max = std::max({std::abs(lo), std::abs(hi), vo.vx_step});
      vo.title = "hzdhlip view: " + setup->robot.file.parent_path().filename().string() +
                 (o->scenario.empty() ? "" : ", " + std::filesystem::path(o->scenario).filename().string());
    }
    auto d = makeData(m);
    cb.reset(m, d.get());
    viz::runViewer(m, d.get(), cb, vo);

    if (o->json) {
      nlohmann::json j;
      j["sim_time"] = d->time;
      j["steps"] = loop ? loop->status().steps : 0;
      j["fell"] = loop ? loop->fell() : false;
      if (loop && loop->fell()) j["fall_reason"] = loop->loop.fallReason();
      double mass = 0;
      for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
      j["model_mass"] = mass;
      const int torso = mj_name2id(m, mjOBJ_BODY, vo.torso_body.c_str());
      if (torso >= 0) {
        j["torso"] = {d->xpos[3 * torso], d->xpos[3 * torso + 1], d->xpos[3 * torso + 2]};
        mjtNum vel[6];  // [angular; linear] at the body origin, world orientation
        mj_objectVelocity(m, d.get(), mjOBJ_BODY, torso, vel, 0);
        j["torso_velocity"] = {vel[3], vel[4], vel[5]};
      }
      if (loop) {
        j["pushes_applied"] = loop->pushes_applied;
        j["push_impulse"] = {loop->impulse.x(), loop->impulse.y(), loop->impulse.z()};
        j["terrain"] = {{"type", loop->terrainType()}, {"geoms", sim::terrainGeomCount(*loop->setup, m)}};
      }
      std::cout << j.dump(2) << "\n";
    }
    return kExitOk;
  };
}

RegisterCommand viewCommand{"view", "Interactive viewer: the walking controller; keys set the velocity command, P pushes",
                    setupView};

}  // namespace
}  // namespace hzdhlip::app
