// Initial guesses for the gait NLP.
//
// kinematicGuess: at every node, inverse kinematics puts the stance foot at the origin,
// the COM on the H-LIP flow at height z0 (problem.comReference) and the swing foot on a
// smooth curve from its start to its touchdown point (peak height 1.25 x swing_clearance
// at mid-step), torso upright, hip yaws and arms at the standing posture; velocities and
// accelerations are central differences of the IK solution in time; then completeGuess.
//
// guessFromGait: the node states and torques of a gait file (resampled in time when the
// node counts differ); accelerations and contact forces from the constrained forward
// dynamics; then completeGuess (which keeps the gait's α when the degree matches).
//
// completeGuess: fills what follows from the states: u, λ by least squares on the
// dynamics (u clamped to its bounds), α by a least-squares fit of the outputs at the
// nodes, q̇⁺ and Λ from the impact map of the last node.
#pragma once

#include <Eigen/Dense>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/hzd/problem.hpp"

namespace hzdhlip::hzd {

Eigen::VectorXd kinematicGuess(const GaitProblem& problem);
Eigen::VectorXd guessFromGait(const GaitProblem& problem, const Gait& gait);

// Whether a gait can serve as guessFromGait's initial guess: node trajectories time, q, qd,
// torque with one row per node (at least 2), and the problem model's coordinates and
// actuators, in order. Throws InputError saying what differs (without a file name: the
// caller knows the file).
void checkInitGait(const GaitProblem& problem, const Gait& gait);

// Which parts completeGuess recomputes.
struct CompleteOptions {
  bool torques = true;   // u, λ from the dynamics
  bool alpha = true;     // α from the outputs
  bool impact = true;    // q̇⁺, Λ from the impact map
};
void completeGuess(const GaitProblem& problem, Eigen::VectorXd& x, const CompleteOptions& what = {});

// Constrained dynamics at (q, q̇, u) with the stance foot held:
//   [D  −J_stᵀ] [q̈]   [B u − H ]
//   [J_st   0 ] [λ] = [−J̇_st q̇ ]
void constrainedAcceleration(const Biped& b, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& u, Eigen::VectorXd& qdd, Eigen::Vector3d& lambda);

// The impact map at the pre-impact state: [D −J_swᵀ; J_sw 0] [q̇⁺; Λ] = [D q̇⁻; 0].
void impactMap(const Biped& b, const Eigen::VectorXd& q, const Eigen::VectorXd& qd_minus,
               Eigen::VectorXd& qd_plus, Eigen::Vector3d& impulse);

// The relabelling: (P q − S p_st(P q), P q̇⁺) (constraints.hpp, RelabelConstraint).
void relabel(const Biped& b, const Eigen::VectorXd& q_minus, const Eigen::VectorXd& qd_plus,
             Eigen::VectorXd& q0, Eigen::VectorXd& qd0);

}  // namespace hzdhlip::hzd
