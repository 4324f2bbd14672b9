// The per-joint Kalman filter (joint_filter.hpp) on data drawn from its own model, where its
// covariance is the error it makes, and on a ramp, which it tracks without a steady error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hzdhlip/estimation/joint_filter.hpp"

namespace hzdhlip::est {
namespace {

// A joint driven by white acceleration noise of density S_a, sampled exactly at 1 kHz (the
// increments of (q, q̇) over dt have the covariance Q of joint_filter.hpp), measured with
// noise σ. After a settling second, the filter's RMS errors over 20 s match the square roots
// of its covariance's diagonal (its own claim, from its Riccati recursion) within 5 %; and,
// being the least-variance linear estimate on this model, its velocity error is below that of
// the raw encoder difference and of a first-order low-pass on it at 250 … 2000 Hz.
TEST(EstimationJointFilter, ErrorsMatchItsCovarianceOnItsOwnModel) {
  const double dt = 1e-3, sigma = 2e-4, s_a = 300;
  JointFilter f(3, 1, 1, {sigma, s_a});  // coordinate 1 is skipped (a base's)
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  // Q's Cholesky factor, to draw the exact increments.
  const double q00 = s_a * dt * dt * dt / 3, q01 = s_a * dt * dt / 2, q11 = s_a * dt;
  const double l00 = std::sqrt(q00), l10 = q01 / l00, l11 = std::sqrt(q11 - l10 * l10);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3), qd = Eigen::VectorXd::Zero(3), meas(3);
  f.reset(0, q);
  Eigen::VectorXd prev = q;
  const double cutoffs[4] = {250, 500, 1000, 2000};
  Eigen::Matrix<double, 3, 4> lpf = Eigen::Matrix<double, 3, 4>::Zero();
  double se_q = 0, se_v = 0, se_raw = 0, se_lpf[4] = {0, 0, 0, 0};
  int count = 0;
  for (int k = 1; k <= 21000; ++k) {
    for (int i : {0, 2}) {
      const double a = n01(rng), b = n01(rng);
      q[i] += dt * qd[i] + l00 * a;
      qd[i] += l10 * a + l11 * b;
      meas[i] = q[i] + sigma * n01(rng);
    }
    meas[1] = 5.0;  // a skipped coordinate is left alone
    f.update(k * dt, meas);
    for (int i : {0, 2}) {
      const double raw = (meas[i] - prev[i]) / dt;
      for (int c = 0; c < 4; ++c) lpf(i, c) += dt / (dt + 1 / (2 * M_PI * cutoffs[c])) * (raw - lpf(i, c));
      if (k > 1000) {
        se_q += std::pow(f.angles()[i] - q[i], 2);
        se_v += std::pow(f.velocities()[i] - qd[i], 2);
        se_raw += std::pow(raw - qd[i], 2);
        for (int c = 0; c < 4; ++c) se_lpf[c] += std::pow(lpf(i, c) - qd[i], 2);
        ++count;
      }
    }
    prev = meas;
  }
  const double rms_q = std::sqrt(se_q / count), rms_v = std::sqrt(se_v / count);
  EXPECT_NEAR(rms_q / std::sqrt(f.covariance()(0, 0)), 1.0, 0.05) << rms_q;
  EXPECT_NEAR(rms_v / std::sqrt(f.covariance()(1, 1)), 1.0, 0.05) << rms_v;
  EXPECT_LT(rms_q, sigma) << "the angle is filtered too";
  EXPECT_LT(rms_v, std::sqrt(se_raw / count));
  for (int c = 0; c < 4; ++c) EXPECT_LT(rms_v, std::sqrt(se_lpf[c] / count)) << cutoffs[c] << " Hz";
  EXPECT_EQ(f.angles()[1], 0.0);
  EXPECT_EQ(f.velocities()[1], 0.0);
}

// A joint at constant speed (0.5 rad/s) from rest at t = 0 with exact encoders: a
// constant-velocity model has no steady error on a ramp, so after 0.5 s the velocity is
// 0.5 rad/s to 1e-6 and the angle exact to 1e-9.
TEST(EstimationJointFilter, TracksARampWithoutSteadyError) {
  JointFilter f(1, 0, 0, {2e-4, 300});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  f.reset(0, q);
  for (int k = 1; k <= 500; ++k) {
    q[0] = 0.5 * k * 1e-3;
    f.update(k * 1e-3, q);
  }
  EXPECT_NEAR(f.velocities()[0], 0.5, 1e-6);
  EXPECT_NEAR(f.angles()[0], q[0], 1e-9);
  f.update(0.5, q);  // not later than the last sample: ignored
  EXPECT_NEAR(f.velocities()[0], 0.5, 1e-6);
}

}  // namespace
}  // namespace hzdhlip::est
