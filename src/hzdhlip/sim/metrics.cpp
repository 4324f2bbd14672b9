// The metrics of a closed-loop run (metrics.hpp): step-averaged velocity errors, distance,
// push recovery.
#include "hzdhlip/sim/metrics.hpp"

#include <cmath>

namespace hzdhlip::sim {

MovingAverage::MovingAverage(size_t n) : buf_(std::max<size_t>(n, 1), 0.0) {}

void MovingAverage::push(double x) {
  if (count_ == buf_.size()) sum_ -= buf_[next_];
  else ++count_;
  buf_[next_] = x;
  sum_ += x;
  next_ = (next_ + 1) % buf_.size();
}

RunMetrics::RunMetrics(const ClosedLoop& loop, double step_period)
    : sc_(loop.scenario()),
      dt_(loop.controlPeriod()),
      win_(static_cast<size_t>(std::lround(step_period / dt_))),
      avx_(win_),
      avy_(win_),
      ayaw_(win_) {
  pushes_.resize(sc_.pushes.size());
  for (size_t i = 0; i < sc_.pushes.size(); ++i) pushes_[i].t = sc_.pushes[i].t;
}

double RunMetrics::yawRate(const ClosedLoop& loop, const mjData* d) {
  const double* R = d->xmat + 9 * loop.torso();
  const double* w = d->qvel + loop.setup().model.baseJoint().dof_adr + 3;
  return R[6] * w[0] + R[7] * w[1] + R[8] * w[2];
}

Eigen::Vector2d RunMetrics::trueComVelocity(const ClosedLoop& loop) const {
  const control::ControllerStatus& st = loop.status();
  if (!loop.estimation()) return Eigen::Vector2d(st.com_vel.x(), st.com_vel.y());
  const Eigen::Vector3d v = dyn::comVelocity(loop.setup().model, loop.truth());
  const double c = std::cos(st.heading), s = std::sin(st.heading);
  return Eigen::Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
}

void RunMetrics::observe(const ClosedLoop& loop, const mjData* d) {
  const int active = loop.activePush();
  if (active >= 0 && active != push_active_) {
    push_active_ = active;
    push_steps_ = 0;
    prev_good_ = false;
  }
  // Velocities averaged over one step period (heading frame) against the command half a
  // window earlier (the centre of the window).
  const double wz = yawRate(loop, d);
  const Eigen::Vector2d vcom = trueComVelocity(loop);
  avx_.push(vcom.x());
  avy_.push(vcom.y());
  ayaw_.push(wz);
  if (avx_.full()) {
    distance_ += std::hypot(avx_.mean(), avy_.mean()) * dt_;
    const double tc = d->time - 0.5 * win_ * dt_;
    if (tc >= sc_.metrics_start) {
      const control::Command ref = sc_.commandAt(tc);
      se_vx_ += std::pow(avx_.mean() - ref.vx, 2);
      se_vy_ += std::pow(avy_.mean() - ref.vy, 2);
      se_yaw_ += std::pow(ayaw_.mean() - ref.yaw_rate, 2);
      ++n_se_;
    }
  }
  pushRecovery(loop);
}

// Recovered: two consecutive touchdowns after the push with the pre-impact H-LIP error
// inside the thresholds; the steps counted are those before the first of them.
void RunMetrics::pushRecovery(const ClosedLoop& loop) {
  const control::ControllerStatus& st = loop.status();
  if (st.steps == last_steps_) return;
  last_steps_ = st.steps;
  if (push_active_ < 0 || pushes_[push_active_].recovered) return;
  ++push_steps_;
  const Eigen::Vector2d ep = (st.impact_p - st.impact_nominal_p).cwiseAbs();
  const Eigen::Vector2d ev = (st.impact_v - st.impact_nominal_v).cwiseAbs();
  PushResult& push = pushes_[push_active_];
  push.peak_error_p = std::max(push.peak_error_p, ep.maxCoeff());
  push.peak_error_v = std::max(push.peak_error_v, ev.maxCoeff());
  const bool good = ep.maxCoeff() < sc_.push_recovery_p && ev.maxCoeff() < sc_.push_recovery_v;
  if (good && prev_good_) {
    push.recovered = true;
    push.recovery_steps = push_steps_ - 1;
  }
  prev_good_ = good;
}

void RunMetrics::finish(SimResult& r) const {
  r.distance = distance_;
  r.pushes = pushes_;
  r.vx_rmse = n_se_ ? std::sqrt(se_vx_ / n_se_) : 0.0;
  r.vy_rmse = n_se_ ? std::sqrt(se_vy_ / n_se_) : 0.0;
  r.yaw_rate_rmse = n_se_ ? std::sqrt(se_yaw_ / n_se_) : 0.0;
}

}  // namespace hzdhlip::sim
