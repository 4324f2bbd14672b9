// The swing-foot references of eq:swf_x_modified .. eq:swf_y_ref_theory.
#include <gtest/gtest.h>

#include <vector>

#include "hzdhlip/control/swing_foot.hpp"
#include "hzdhlip/gait/bezier.hpp"

namespace hzdhlip::control {
namespace {

const std::vector<double> kBx = {-0.1, -0.1, 0.1, 0.1, 0.1, 0.1};   // −ℓ → ℓ
const std::vector<double> kBxCurved = {-0.08, -0.12, 0.0, 0.15, 0.11, 0.1};
const std::vector<double> kBy = {-0.16, -0.16, -0.16, -0.16, -0.16, -0.16};
const std::vector<double> kByCurved = {-0.16, -0.2, -0.18, -0.14, -0.15, -0.16};

TEST(ControlSwingFoot, NormalisedXRunsFromZeroToOne) {
  for (const auto* b : {&kBx, &kBxCurved}) {
    EXPECT_NEAR(normalisedSwingX(*b, 0.0).value, 0.0, 1e-15);
    EXPECT_NEAR(normalisedSwingX(*b, 1.0).value, 1.0, 1e-15);
    // eq:swf_x_modified at an inner point.
    const double tau = 0.37;
    EXPECT_NEAR(normalisedSwingX(*b, tau).value, (bezier(*b, tau) - b->front()) / (b->back() - b->front()), 1e-15);
  }
}

TEST(ControlSwingFoot, NormalisedYStartsAtOne) {
  EXPECT_NEAR(normalisedSwingY(kByCurved, 0.0).value, 1.0, 1e-15);
  EXPECT_NEAR(normalisedSwingY(kByCurved, 0.6).value, bezier(kByCurved, 0.6) / -0.16, 1e-15);
  // Invariant under mirroring (b → −b), which right stance relies on.
  std::vector<double> mirrored;
  for (double c : kByCurved) mirrored.push_back(-c);
  EXPECT_NEAR(normalisedSwingY(mirrored, 0.6).value, normalisedSwingY(kByCurved, 0.6).value, 1e-15);
}

TEST(ControlSwingFoot, ReferenceEndpoints) {
  const double p0x = -0.07, lx = 0.13, p0y = -0.15, ly = -0.19;
  for (const auto* b : {&kBx, &kBxCurved}) {
    EXPECT_NEAR(swingXReference(*b, 0.0, p0x, lx).p, p0x, 1e-15);  // starts where the foot is
    EXPECT_NEAR(swingXReference(*b, 1.0, p0x, lx).p, lx, 1e-15);   // lands at the H-LIP step
  }
  EXPECT_NEAR(swingYReference(kBy, 0.0, p0y, ly).p, p0y, 1e-15);
  EXPECT_NEAR(swingYReference(kBy, 1.0, p0y, ly).p, ly, 1e-15);  // b_y(1) = b_y(0)
  // eq:swf_x_ref_theory at an inner point, written out.
  const double tau = 0.4;
  const double bb = normalisedSwingX(kBxCurved, tau).value;
  EXPECT_NEAR(swingXReference(kBxCurved, tau, p0x, lx).p,
              (1 - tau) * p0x + tau * ((1 - bb) * kBxCurved.front() + bb * lx), 1e-15);
  // τ is clamped.
  EXPECT_NEAR(swingXReference(kBx, 1.3, p0x, lx).p, lx, 1e-15);
}

TEST(ControlSwingFoot, DegenerateGaitFallsBackToSmoothstep) {
  const std::vector<double> zero(6, 0.0);  // the in-place gait: b_x ≡ 0
  EXPECT_NEAR(normalisedSwingX(zero, 0.5).value, 0.5, 1e-15);
  EXPECT_NEAR(swingXReference(zero, 0.0, 0.02, -0.03).p, 0.02, 1e-15);
  EXPECT_NEAR(swingXReference(zero, 1.0, 0.02, -0.03).p, -0.03, 1e-15);
  EXPECT_NEAR(normalisedSwingY(zero, 0.5).value, 1.0, 1e-15);
}

TEST(ControlSwingFoot, RateMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (double tau : {0.1, 0.5, 0.9}) {
    const auto fx = [&](double t) { return swingXReference(kBxCurved, t, -0.05, 0.12).p; };
    const auto fy = [&](double t) { return swingYReference(kByCurved, t, -0.14, -0.18).p; };
    EXPECT_NEAR(swingXReference(kBxCurved, tau, -0.05, 0.12).dp_dtau, (fx(tau + h) - fx(tau - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(swingYReference(kByCurved, tau, -0.14, -0.18).dp_dtau, (fy(tau + h) - fy(tau - h)) / (2 * h), 1e-7);
  }
}

// dp/dℓ (the reference's rate when the step moves) against finite differences in the step.
TEST(ControlSwingFoot, StepDerivativeMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (double tau : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const auto fx = [&](double l) { return swingXReference(kBxCurved, tau, -0.05, l).p; };
    const auto fy = [&](double l) { return swingYReference(kByCurved, tau, -0.14, l).p; };
    EXPECT_NEAR(swingXReference(kBxCurved, tau, -0.05, 0.12).dp_dstep, (fx(0.12 + h) - fx(0.12 - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(swingYReference(kByCurved, tau, -0.14, -0.18).dp_dstep, (fy(-0.18 + h) - fy(-0.18 - h)) / (2 * h),
                1e-8);
  }
  EXPECT_EQ(swingYReference(kByCurved, 0.0, -0.14, -0.18).dp_dstep, 0.0);  // the foot starts where it is
}

}  // namespace
}  // namespace hzdhlip::control
