// The step law's pre-impact prediction against the simulated robot (MuJoCo, true state): over
// the steps of a run, the state predicted at mid-step (τ = 0.5) to the end of the step, by the
// LIP from the COM velocity and by the ALIP from the angular momentum about the stance foot,
// against the state at the impact, per plane. The lateral step law predicts with the ALIP
// (stage_stepping.cpp), the sagittal one with the LIP (docs/results.md, "Step-to-step
// prediction").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/sim/closed_loop.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "support/sim_support.hpp"

namespace hzdhlip::sim {
namespace {

const SimSetup& setup() { return testing::bundledSetup(); }

// COM position, COM velocity and L / (m H) about the stance foot, heading frame, per plane.
struct PlaneState {
  Eigen::Vector2d p, v, vl;
};

// RMS errors per plane (0 sagittal, 1 lateral).
struct PredictionErrors {
  int steps = 0;
  Eigen::Vector2d p_lip, p_alip;  // of the predicted pre-impact position [m]
  Eigen::Vector2d v_lip, v_alip;  // of the velocity state each one predicts [m/s]
};

PredictionErrors predictionErrors(const std::string& yaml) {
  const Scenario sc = parseScenario(yaml, "prediction");
  ClosedLoop loop(setup(), sc);
  MjDataPtr d = makeData(loop.model());
  loop.reset(d.get());
  const dyn::Model& model = setup().model;
  dyn::Data<double> kin(model);
  const double z0 = setup().library.gaits.front().z0;
  PlaneState prev{}, pred_lip{}, pred_alip{};
  bool predicted = false, pushed = false;  // pushed: a push acted after the prediction
  int last_steps = 0;
  Eigen::Vector2d se_p[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  Eigen::Vector2d se_v[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  PredictionErrors e;
  while (d->time < sc.duration && !loop.fell()) {
    loop.control(d.get(), sc.commandAt(d->time));
    const control::ControllerStatus& st = loop.status();
    dyn::forwardKinematics(model, kin, loop.state().q);
    dyn::forwardVelocity(model, kin, loop.state().qd);
    const Eigen::Vector3d c = dyn::comPosition(model, kin);
    const Eigen::Vector3d L = dyn::angularMomentum(model, kin, Eigen::Vector3d(st.stance_foot));
    const double ch = std::cos(st.heading), sh = std::sin(st.heading);
    const Eigen::Matrix2d Rt = (Eigen::Matrix2d() << ch, sh, -sh, ch).finished();
    const Eigen::Vector2d Lh = Rt * L.head<2>();
    const double mH = model.total_mass * (c.z() - st.stance_foot.z());
    const PlaneState now{st.com_rel, st.com_vel, Eigen::Vector2d(Lh.y() / mH, -Lh.x() / mH)};
    if (st.steps != last_steps) {
      // The impact: the last tick's state is the pre-impact state of the step that ended.
      if (predicted && !pushed && last_steps >= 2) {
        ++e.steps;
        se_p[0] += (pred_lip.p - prev.p).cwiseAbs2();
        se_p[1] += (pred_alip.p - prev.p).cwiseAbs2();
        se_v[0] += (pred_lip.v - prev.v).cwiseAbs2();
        se_v[1] += (pred_alip.vl - prev.vl).cwiseAbs2();
      }
      last_steps = st.steps;
      predicted = false;
      pushed = false;
    } else if (!predicted && st.tau >= 0.5) {
      HlipParams hp;
      hp.z0 = z0;
      hp.t_ssp = st.hlip_period;
      const Hlip hl(hp);
      const double t_rem = st.hlip_period - (d->time - st.t_step_start);
      for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d a = hl.predictPreImpact(now.p[k], now.v[k], t_rem);
        const Eigen::Vector2d b = hl.predictPreImpact(now.p[k], now.vl[k], t_rem);
        pred_lip.p[k] = a[0];
        pred_lip.v[k] = a[1];
        pred_alip.p[k] = b[0];
        pred_alip.vl[k] = b[1];
      }
      predicted = true;
    }
    prev = now;
    pushed = pushed || (predicted && loop.pushForce().norm() > 0);
    loop.physics(d.get());
  }
  EXPECT_FALSE(loop.fell()) << loop.fallReason();
  const double n = std::max(1, e.steps);
  e.p_lip = (se_p[0] / n).cwiseSqrt();
  e.p_alip = (se_p[1] / n).cwiseSqrt();
  e.v_lip = (se_v[0] / n).cwiseSqrt();
  e.v_alip = (se_v[1] / n).cwiseSqrt();
  return e;
}

// Walking in place with four pushes (6 N s lateral both ways, 4 N s sagittal both ways) and
// walking forward at 0.4 m/s, the prediction made at τ = 0.5 against the state at the impact
// (steps with a push after the prediction left out: a prediction cannot know it).
// Lateral, the ALIP predicts its velocity state several times better than the LIP the COM
// velocity (measured: 0.0070 against 0.0275 m/s with the pushes, 0.0035 against 0.0254
// walking): the swing leg's momentum, which L about the stance foot carries and the COM
// velocity does not. Sagittal at 0.4 m/s the LIP is the better one (0.0087 against 0.0181 m/s).
// Both predict the position within a few millimetres (at most 3.3 mm).
TEST(SimPrediction, LateralAlipPredictsItsVelocityStateBetterThanTheLip) {
  const PredictionErrors push = predictionErrors(R"(
duration: 10.0
command: [[0, 0, 0, 0]]
pushes:
  - {t: 3.0, force: [0, 60, 0], duration: 0.1}
  - {t: 4.6, force: [0, -60, 0], duration: 0.1}
  - {t: 6.3, force: [40, 0, 0], duration: 0.1}
  - {t: 8.0, force: [-40, 0, 0], duration: 0.1}
)");
  const PredictionErrors walk = predictionErrors("duration: 8.0\ncommand: [[0, 0, 0, 0], [2.0, 0.4, 0, 0]]\n");
  for (const auto* e : {&push, &walk}) {
    for (int k = 0; k < 2; ++k) {
      std::printf("steps %d, plane %c: p RMS lip %.4f alip %.4f m, v RMS lip %.4f alip %.4f m/s\n", e->steps, "xy"[k],
                  e->p_lip[k], e->p_alip[k], e->v_lip[k], e->v_alip[k]);
    }
    EXPECT_GT(e->steps, 25);
    EXPECT_LT(e->p_lip.maxCoeff(), 0.006);
    EXPECT_LT(e->p_alip.maxCoeff(), 0.006);
    EXPECT_LT(e->v_alip.y(), 0.5 * e->v_lip.y()) << "lateral";
  }
  EXPECT_LT(walk.v_lip.x(), walk.v_alip.x()) << "sagittal, walking at 0.4 m/s";
}

}  // namespace
}  // namespace hzdhlip::sim
