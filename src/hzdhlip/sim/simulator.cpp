#include "hzdhlip/sim/simulator.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <memory>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/estimation/sim_estimation.hpp"
#include "hzdhlip/model/mujoco_messages.hpp"
#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/sim/start.hpp"
#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/terrain/terrain.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {

std::filesystem::path defaultLibraryPath() { return dataDir() / "gaits" / "adam_library.yaml"; }

control::ControllerConfig controllerConfigFor(const SimSetup& setup, const Scenario& sc) {
  if (sc.controller_overrides.empty()) return setup.controller;
  return control::applyControllerConfig(sc.controller_overrides, setup.controller, sc.name + ": controller");
}

SimSetup loadSimSetup(const std::filesystem::path& model_file, const std::filesystem::path& robot_file,
                      const std::filesystem::path& library_file, const std::filesystem::path& controller_file) {
  SimSetup s;
  s.robot = loadRobotConfig(robot_file.empty() ? defaultRobotConfigPath() : robot_file);
  s.scene_file = model_file.empty() ? s.robot.model : model_file;
  s.mj = loadMujocoModel(s.scene_file);
  s.model = dyn::buildModel(s.mj.get());
  // Defaults: the robot file's library and controller, else the bundled ADAM ones.
  const std::filesystem::path lib = !library_file.empty()  ? library_file
                                    : !s.robot.library.empty() ? s.robot.library
                                                               : defaultLibraryPath();
  const std::filesystem::path ctl = !controller_file.empty()  ? controller_file
                                    : !s.robot.controller.empty() ? s.robot.controller
                                                                  : control::defaultControllerConfigPath();
  s.library = loadGaitLibrary(lib);
  s.controller = control::loadControllerConfig(ctl);
  return s;
}

namespace {

// Trailing moving average over a fixed number of samples.
struct MovingAverage {
  std::vector<double> buf;
  size_t next = 0, count = 0;
  double sum = 0;
  explicit MovingAverage(size_t n) : buf(std::max<size_t>(n, 1), 0.0) {}
  void push(double x) {
    if (count == buf.size()) sum -= buf[next];
    else ++count;
    buf[next] = x;
    sum += x;
    next = (next + 1) % buf.size();
  }
  bool full() const { return count == buf.size(); }
  double mean() const { return count ? sum / count : 0.0; }
};

}  // namespace

SimResult simulate(const SimSetup& setup, const Scenario& sc, const SimOptions& opt) {
  // The simulated robot: the scene with the scenario's terrain, and the model mismatch
  // applied. The controller keeps the nominal model (setup.model).
  MjModelPtr sim_model = scenarioModel(setup, sc);
  const mjModel* m = sim_model.get();
  const dyn::Model& model = setup.model;
  MjDataPtr dptr = makeData(m);
  mjData* d = dptr.get();
  SimResult res;

  // Physics steps per control tick.
  const double ratio = 1.0 / (sc.control_rate * m->opt.timestep);
  const int n_sub = static_cast<int>(std::lround(ratio));
  if (n_sub < 1 || std::abs(ratio - n_sub) > 1e-6) {
    throw InputError(sc.name + ": key 'control_rate': expected a divisor of the physics rate " +
                     std::to_string(1.0 / m->opt.timestep) + " Hz, got " + std::to_string(sc.control_rate));
  }
  const double dt_ctl = n_sub * m->opt.timestep;

  // Start: standing, both feet on the floor, the COM above them (startStanding).
  int base_qadr = -1, base_dadr = -1, base_q = 0;
  for (const auto& jm : model.joints) {
    if (jm.free) {
      base_q = jm.q_index;
      base_qadr = jm.qpos_adr;
      base_dadr = jm.dof_adr;
    }
  }
  if (base_qadr < 0) throw InputError("simulate: the model has no floating base (free joint)");
  startStanding(m, d, model, setup.robot, setup.library.gaits.front().z0);
  int foot_geom[2];
  for (int s = 0; s < 2; ++s) {
    const auto& f = setup.robot.foot(static_cast<Side>(s));
    foot_geom[s] = mj_name2id(m, mjOBJ_GEOM, f.geom.c_str());
  }
  const int torso = mj_name2id(m, mjOBJ_BODY, setup.robot.torso_body.c_str());
  if (torso < 0) throw InputError(setup.robot.file.string() + ": torso body '" + setup.robot.torso_body + "' not in the model");
  const ScenarioPushes pushes(m, sc, torso);

  control::Controller ctl(model, setup.robot, setup.library, controllerConfigFor(setup, sc));
  control::RobotState state;
  state.q.resize(model.n);
  state.qd.resize(model.n);
  state.contact_known = true;
  Eigen::VectorXd torque(model.nu);

  auto readTrueState = [&]() {
    state.t = d->time;
    dyn::fromMujoco(model, d->qpos, d->qvel, state.q, state.qd);
    state.contact[0] = state.contact[1] = false;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      for (int s = 0; s < 2; ++s) {
        if (c.geom1 == foot_geom[s] || c.geom2 == foot_geom[s]) {
          state.contact[s] = true;
          res.max_foothold_height = std::max(res.max_foothold_height, c.pos[2]);
        }
      }
    }
  };
  // Fall: a robot geom other than the feet touches anything, or the torso is too low.
  auto checkFall = [&]() -> bool {
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      for (int g : {c.geom1, c.geom2}) {
        if (m->geom_bodyid[g] == 0 || g == foot_geom[0] || g == foot_geom[1]) continue;
        const int other = g == c.geom1 ? c.geom2 : c.geom1;
        const char* nm = mj_id2name(m, mjOBJ_GEOM, g);
        const char* on = mj_id2name(m, mjOBJ_GEOM, other);
        res.fall_reason = fmt::format("geom '{}' touched {} '{}' at t = {:.3f} s, at ({:.3f}, {:.3f}, {:.3f}) m",
                                      nm ? nm : "?", m->geom_bodyid[other] == 0 ? "the ground" : "the robot's", on ? on : "?",
                                      d->time, c.pos[0], c.pos[1], c.pos[2]);
        return true;
      }
    }
    if (d->xpos[3 * torso + 2] < sc.fall_height) {
      res.fall_reason = fmt::format("torso below {:.2f} m at t = {:.3f} s", sc.fall_height, d->time);
      return true;
    }
    return false;
  };

  // State estimation (estimator: kalman): the controller sees the filter's estimate.
  std::unique_ptr<est::SimulatedEstimation> estimation;
  if (sc.estimator == "kalman") {
    estimation = std::make_unique<est::SimulatedEstimation>(model, m, torso, sc.sensors,
                                                            static_cast<unsigned>(sc.seed));
    estimation->reset(m, d);
  }
  auto readState = [&]() {
    readTrueState();
    if (estimation) estimation->step(m, d, state.q, state.qd, sc.metrics_start);
  };
  // The true state's kinematics, once per tick where needed: for the metrics under the
  // estimator and for the log's true columns.
  dyn::Data<double> truth_data(model);
  Eigen::VectorXd q_true(model.n), qd_true(model.n);
  const bool need_truth = estimation || !opt.log.empty();
  auto updateTruth = [&]() {
    dyn::fromMujoco(model, d->qpos, d->qvel, q_true, qd_true);
    dyn::forwardKinematics(model, truth_data, q_true);
    dyn::forwardVelocity(model, truth_data, qd_true);
  };
  // Metrics use the true COM velocity in the heading frame (not the estimate).
  auto trueComVelocity = [&]() -> Eigen::Vector2d {
    if (!estimation) return Eigen::Vector2d(ctl.status().com_vel.x(), ctl.status().com_vel.y());
    const Eigen::Vector3d v = dyn::comVelocity(model, truth_data);
    const double c = std::cos(ctl.status().heading), s = std::sin(ctl.status().heading);
    return Eigen::Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
  };
  // Actuator delay (mismatch.actuator_delay).
  ActuatorDelay delay_line(model.nu, sc.mismatch.actuator_delay, dt_ctl);
  Eigen::VectorXd applied(model.nu);

  readState();
  ctl.reset(state);
  const control::ControllerStatus& st = ctl.status();

  // Metrics: velocities averaged over one step period (heading frame) against the command
  // half a window earlier (the centre of the window).
  const double T = setup.library.gaits.front().period;
  const size_t win = static_cast<size_t>(std::lround(T / dt_ctl));
  MovingAverage avx(win), avy(win), ayaw(win);
  double se_vx = 0, se_vy = 0, se_yaw = 0;
  long n_se = 0;
  // Push recovery bookkeeping.
  res.pushes.resize(sc.pushes.size());
  for (size_t i = 0; i < sc.pushes.size(); ++i) res.pushes[i].t = sc.pushes[i].t;
  int push_active = -1, push_steps = 0, last_steps = 0;
  bool prev_good = false;

  std::string log;
  if (!opt.log.empty()) {
    log.reserve(static_cast<size_t>(sc.duration * sc.control_rate * 400));
    log += "t,cmd_vx,cmd_vy,cmd_yaw_rate,stance,steps,tau,stance_foot_x,stance_foot_y,stance_foot_z,heading,"
           "com_x,com_y,com_vx,com_vy,pre_p_x,pre_p_y,pre_v_x,pre_v_y,nom_p_x,nom_p_y,nom_v_x,nom_v_y,"
           "step_nom_x,step_nom_y,step_raw_x,step_raw_y,step_x,step_y,gait_vx,swing_ref_x,swing_ref_y,"
           "swing_ref_z,swing_x,swing_y,swing_z,torso_z,torso_roll,torso_pitch,torso_yaw,fx,fy,fz,ik_residual,"
           "yaw_rate,ang_mom_x,ang_mom_y,ang_mom_z,contact_left,contact_right,yaw_moment_left,yaw_moment_right,"
           "torsion_left,torsion_right";
    for (int a = 0; a < m->nu; ++a) log += std::string(",tau_") + mj_id2name(m, mjOBJ_ACTUATOR, a);
    log += "\n";
  }

  double ctl_sum = 0, ctl_max = 0;
  long ticks = 0;
  double next_progress = 5.0;
  const auto wall0 = std::chrono::steady_clock::now();
  while (d->time < sc.duration - 1e-9) {
    readState();
    const control::Command cmd = sc.commandAt(d->time);
    const auto c0 = std::chrono::steady_clock::now();
    ctl.update(state, cmd, torque);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count();
    ctl_sum += us;
    ctl_max = std::max(ctl_max, us);
    ++ticks;
    if (st.safe_stop) res.safe_stop = true;
    if (sc.mismatch.actuator_delay > 0) {
      delay_line.step(d->time, torque, applied);
    } else {
      applied = torque;
    }
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = applied[a];

    // Pushes (world-frame force at the body's COM).
    const Eigen::Vector3d fsum = pushes.apply(m, d, d->time);
    const int active = pushes.activeAt(d->time);
    if (active >= 0 && active != push_active) {
      push_active = active;
      push_steps = 0;
      prev_good = false;
    }

    // Metrics on the tick's measurements.
    // World yaw rate of the torso (the free joint's qvel[3..5] is in the body frame).
    const double* R = d->xmat + 9 * torso;
    const double* w = d->qvel + base_dadr + 3;
    const double wz = R[6] * w[0] + R[7] * w[1] + R[8] * w[2];
    if (need_truth) updateTruth();
    const Eigen::Vector2d vcom = trueComVelocity();
    avx.push(vcom.x());
    avy.push(vcom.y());
    ayaw.push(wz);
    if (avx.full()) {
      res.distance += std::hypot(avx.mean(), avy.mean()) * dt_ctl;
      const double tc = d->time - 0.5 * win * dt_ctl;
      if (tc >= sc.metrics_start) {
        const control::Command ref = sc.commandAt(tc);
        se_vx += std::pow(avx.mean() - ref.vx, 2);
        se_vy += std::pow(avy.mean() - ref.vy, 2);
        se_yaw += std::pow(ayaw.mean() - ref.yaw_rate, 2);
        ++n_se;
      }
    }
    if (st.steps != last_steps) {
      last_steps = st.steps;
      if (push_active >= 0 && !res.pushes[push_active].recovered) {
        ++push_steps;
        const Eigen::Vector2d ep = (st.impact_p - st.impact_nominal_p).cwiseAbs();
        const Eigen::Vector2d ev = (st.impact_v - st.impact_nominal_v).cwiseAbs();
        const bool good = ep.maxCoeff() < sc.push_recovery_p && ev.maxCoeff() < sc.push_recovery_v;
        if (good && prev_good) {
          res.pushes[push_active].recovered = true;
          res.pushes[push_active].recovery_steps = push_steps - 1;
        }
        prev_good = good;
      }
    }
    if (!opt.log.empty()) {
      fmt::format_to(std::back_inserter(log),
                     "{:.4f},{:.4f},{:.4f},{:.4f},{},{},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},"
                     "{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},"
                     "{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},"
                     "{:.5f},{:.5f},{:.5f},{:.5f},{:.2f},{:.2f},{:.2f},{:.2e}",
                     d->time, cmd.vx, cmd.vy, cmd.yaw_rate, sideName(st.stance), st.steps, st.tau,
                     st.stance_foot.x(), st.stance_foot.y(), st.stance_foot.z(), st.heading, st.com_rel.x(),
                     st.com_rel.y(), st.com_vel.x(), st.com_vel.y(), st.pre_impact_p.x(), st.pre_impact_p.y(),
                     st.pre_impact_v.x(), st.pre_impact_v.y(), st.nominal_p.x(), st.nominal_p.y(),
                     st.nominal_v.x(), st.nominal_v.y(), st.step_nominal.x(), st.step_nominal.y(),
                     st.step_raw.x(), st.step_raw.y(), st.step.x(), st.step.y(), st.gait_vx,
                     st.swing_target.x(), st.swing_target.y(), st.swing_target.z(), st.swing_foot.x(),
                     st.swing_foot.y(), st.swing_foot.z(), d->xpos[3 * torso + 2], state.q[base_q + 3], state.q[base_q + 4], state.q[base_q + 5], fsum.x(), fsum.y(), fsum.z(), st.ik_residual);
      // The true torso yaw rate and the robot's angular momentum about its COM (world frame).
      const Eigen::Vector3d c = dyn::comPosition(model, truth_data);
      const Eigen::Vector3d am = dyn::angularMomentum(model, truth_data, c);
      // Each foot's contact forces: their moment about the vertical through the COM (what
      // changes ang_mom_z) and the torsional friction alone [N m].
      double yaw_moment[2] = {0, 0}, torsion[2] = {0, 0};
      for (int i = 0; i < d->ncon; ++i) {
        const mjContact& con = d->contact[i];
        for (int f = 0; f < 2; ++f) {
          if (con.geom1 != foot_geom[f] && con.geom2 != foot_geom[f]) continue;
          mjtNum cf[6];
          mj_contactForce(m, d, i, cf);
          // The contact frame's rows are the normal and the tangents; the force is on geom2.
          const double sign = con.geom2 == foot_geom[f] ? 1.0 : -1.0;
          Eigen::Vector3d F = Eigen::Vector3d::Zero(), Tq = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d axis(con.frame[3 * k], con.frame[3 * k + 1], con.frame[3 * k + 2]);
            F += sign * cf[k] * axis;
            if (con.dim > 3) Tq += sign * cf[3 + k] * axis;
          }
          const Eigen::Vector3d r = Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]) - c;
          yaw_moment[f] += r.cross(F).z() + Tq.z();
          torsion[f] += Tq.z();
        }
      }
      fmt::format_to(std::back_inserter(log), ",{:.5f},{:.5f},{:.5f},{:.5f},{:d},{:d},{:.4f},{:.4f},{:.4f},{:.4f}", wz,
                     am.x(), am.y(), am.z(), static_cast<int>(state.contact[0]), static_cast<int>(state.contact[1]),
                     yaw_moment[0], yaw_moment[1], torsion[0], torsion[1]);
      for (int a = 0; a < m->nu; ++a) fmt::format_to(std::back_inserter(log), ",{:.2f}", torque[a]);
      log += '\n';
    }

    // Physics.
    for (int k = 0; k < n_sub; ++k) mj_step(m, d);
    throwIfSimulationReset(d);  // a run MuJoCo reset (huge push) is a failed run, not a fall
    if (opt.on_tick) opt.on_tick(m, d);
    if (checkFall()) {
      res.fell = true;
      break;
    }
    if (opt.progress && d->time >= next_progress) {
      spdlog::info("sim {}: t = {:.1f} / {:.1f} s, {} steps", sc.name, d->time, sc.duration, st.steps);
      next_progress += 5.0;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.sim_time = d->time;
  res.final_position = Eigen::Vector3d(d->xpos[3 * torso], d->xpos[3 * torso + 1], d->xpos[3 * torso + 2]);
  res.steps = st.steps;
  res.vx_rmse = n_se ? std::sqrt(se_vx / n_se) : 0.0;
  res.vy_rmse = n_se ? std::sqrt(se_vy / n_se) : 0.0;
  res.yaw_rate_rmse = n_se ? std::sqrt(se_yaw / n_se) : 0.0;
  res.realtime_factor = wall > 0 ? res.sim_time / wall : 0.0;
  res.control_us_mean = ticks ? ctl_sum / ticks : 0.0;
  res.control_us_max = ctl_max;
  if (estimation) {
    const auto e = estimation->errors();
    res.est_position_rms = e.position_rms;
    res.est_velocity_rms = e.velocity_rms;
    res.est_orientation_rms = e.orientation_rms;
    spdlog::debug("sim {}: estimate RMS errors: position {:.4f} m, velocity {:.4f} m/s, orientation {:.4f} rad",
                  sc.name, e.position_rms, e.velocity_rms, e.orientation_rms);
  }
  if (!opt.log.empty()) writeFileAtomic(opt.log, [&](std::ostream& os) { os << log; });
  return res;
}

}  // namespace hzdhlip::sim
