// The step law's pre-impact prediction against the simulated robot (MuJoCo, true state): over
// the steps of a run with pushes, the state predicted at mid-step (τ = 0.5) to the end of the
// step, by the LIP from the COM velocity and by the ALIP from the angular momentum about the
// stance foot (the ALIP), against the state at the impact. (A step law on the ALIP's state
// recovered fewer lateral pushes than the LIP's: docs/results.md, "Push recovery".)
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

struct PredictionErrors {
  int steps = 0;
  double p_lip = 0, p_alip = 0;    // RMS error of the predicted pre-impact position [m]
  double v_lip = 0, v_alip = 0;    // ... of the velocity state each one regulates [m/s]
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
  bool predicted = false;
  int last_steps = 0;
  double se_p[2] = {0, 0}, se_v[2] = {0, 0};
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
      if (predicted && last_steps >= 2) {
        ++e.steps;
        se_p[0] += (pred_lip.p - prev.p).squaredNorm();
        se_p[1] += (pred_alip.p - prev.p).squaredNorm();
        se_v[0] += (pred_lip.v - prev.v).squaredNorm();
        se_v[1] += (pred_alip.vl - prev.vl).squaredNorm();
      }
      last_steps = st.steps;
      predicted = false;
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
    loop.physics(d.get());
  }
  EXPECT_FALSE(loop.fell()) << loop.fallReason();
  const double n = std::max(1, e.steps) * 2.0;  // two planes per step
  e.p_lip = std::sqrt(se_p[0] / n);
  e.p_alip = std::sqrt(se_p[1] / n);
  e.v_lip = std::sqrt(se_v[0] / n);
  e.v_alip = std::sqrt(se_v[1] / n);
  return e;
}

// Walking in place with four pushes (6 N s lateral both ways, 4 N s sagittal both ways) and
// walking forward at 0.4 m/s, the prediction made at τ = 0.5 against the state at the impact:
// the ALIP predicts its velocity state (L / (m H) about the stance foot) better than the LIP
// predicts the COM velocity (measured: 0.056 against 0.059 m/s with the pushes, 0.013 against
// 0.024 m/s walking), and both predict the position within a few millimetres (the LIP
// slightly better: 3.2 / 3.7 mm and 1.4 / 2.3 mm).
TEST(SimPrediction, AlipPredictsItsVelocityStateBetterThanTheLip) {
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
    std::printf("steps %d: p RMS lip %.4f alip %.4f m, v RMS lip %.4f alip %.4f m/s\n", e->steps, e->p_lip, e->p_alip,
                e->v_lip, e->v_alip);
    EXPECT_GT(e->steps, 25);
    EXPECT_LT(e->p_lip, 0.005);
    EXPECT_LT(e->p_alip, 0.005);
    EXPECT_LT(e->v_alip, e->v_lip);
  }
  EXPECT_LT(walk.v_alip, 0.7 * walk.v_lip) << "walking: the swing leg's momentum, which L about the foot carries";
}

}  // namespace
}  // namespace hzdhlip::sim
