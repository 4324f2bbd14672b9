// Assembling one speed's gait problem: variables, bounds, constraint and cost blocks (problem.hpp).
#include "hzdhlip/hzd/problem.hpp"

#include <algorithm>

#include <cmath>
#include <limits>
#include <sstream>

#include "hzdhlip/hzd/constraints.hpp"
#include "hzdhlip/hzd/costs.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::hzd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Hlip makeHlip(const HzdConfig& c, const Biped& b) {
  return Hlip(HlipParams{c.z0, c.period, 0.0, std::abs(b.model.gravity.z())});
}

}  // namespace

GaitProblem::GaitProblem(const Biped& biped, const HzdConfig& config, double vx)
    : biped_(biped), config_(config), vx_(vx), hlip_(makeHlip(config, biped)) {
  config_.validate();
  if (!std::isfinite(vx)) throw InputError("gait request: vx: expected a finite speed");
  const double step = std::abs(vx) * config.period;
  if (step > config.max_step_length) {
    std::ostringstream s;
    s << "gait request: vx = " << vx << " m/s needs a step of " << step << " m in T = " << config.period
      << " s, beyond max_step_length = " << config.max_step_length << " m";
    throw InputError(s.str());
  }
  const int n = biped.n(), nu = biped.nu();
  layout_ = VariableLayout(n, nu, biped.outputs(), config.intervals, config.bezier_degree, config.period,
                           config.weight_cot > 0 && config.cot_smoothing == 0 ? nu : 0);
  const VariableLayout& L = layout_;

  // H-LIP pre-impact targets: P1 in x, P2 (left stance) in y.
  const HlipOrbitState p1 = hlip_.orbitP1(vx);
  const HlipP2Orbit p2 = hlip_.orbitP2(config.vy, config.step_width);
  target_ << p1.p, p1.v, p2.left.p, p2.left.v;

  u_max_.resize(nu);
  for (int i = 0; i < nu; ++i) u_max_[i] = std::min(config.torque_limit, biped.model.torque_limit[i]);

  // ---- Variable bounds and typical magnitudes.
  const int N = L.size();
  x_lower_ = Eigen::VectorXd::Constant(N, -kInf);
  x_upper_ = Eigen::VectorXd::Constant(N, kInf);
  x_typical_ = Eigen::VectorXd::Ones(N);
  const int bz = biped.base + 2;
  for (int k = 0; k < L.nodes(); ++k) {
    for (int i = 0; i < n; ++i) {
      x_lower_[L.q(k) + i] = biped.q_lower[i];
      x_upper_[L.q(k) + i] = biped.q_upper[i];
      x_lower_[L.qd(k) + i] = -config.velocity_limit;
      x_upper_[L.qd(k) + i] = config.velocity_limit;
      x_lower_[L.qdd(k) + i] = -config.acceleration_limit;
      x_upper_[L.qdd(k) + i] = config.acceleration_limit;
      x_typical_[L.qd(k) + i] = 1.0;
      x_typical_[L.qdd(k) + i] = 10.0;
    }
    // Torso: height above the ground, tilt within base_tilt_limit.
    x_lower_[L.q(k) + bz] = 0.2;
    x_upper_[L.q(k) + bz] = 1.5;
    for (int a = 3; a < 6; ++a) {
      x_lower_[L.q(k) + biped.base + a] = -config.base_tilt_limit;
      x_upper_[L.q(k) + biped.base + a] = config.base_tilt_limit;
    }
    // Torso pitch within its own range as well.
    x_lower_[L.q(k) + biped.base + 4] = std::max(-config.base_tilt_limit, config.torso_pitch_min);
    x_upper_[L.q(k) + biped.base + 4] = std::min(config.base_tilt_limit, config.torso_pitch_max);
    x_lower_[L.q(k) + biped.base + 5] = std::max(-config.base_tilt_limit, -config.torso_yaw_limit);
    x_upper_[L.q(k) + biped.base + 5] = std::min(config.base_tilt_limit, config.torso_yaw_limit);
    // Hip yaws (the first joint of a leg of four) within ±hip_yaw_limit.
    if (biped.stance_chain.size() == 4) {
      for (int j : {biped.stance_chain.front(), biped.swing_chain.front()}) {
        x_lower_[L.q(k) + j] = std::max(biped.q_lower[j], -config.hip_yaw_limit);
        x_upper_[L.q(k) + j] = std::min(biped.q_upper[j], config.hip_yaw_limit);
        if (x_lower_[L.q(k) + j] > x_upper_[L.q(k) + j]) {
          std::ostringstream m;
          m << "hzd config: key 'hip_yaw_limit': ±" << config.hip_yaw_limit << " rad leaves nothing of the range ["
            << biped.q_lower[j] << ", " << biped.q_upper[j] << "] of '" << biped.model.coordinate_names[j] << "' in "
            << biped.model_file.string();
          throw InputError(m.str());
        }
      }
    }
    for (int i = 0; i < nu; ++i) {
      x_lower_[L.u(k) + i] = -u_max_[i];
      x_upper_[L.u(k) + i] = u_max_[i];
      x_typical_[L.u(k) + i] = 5.0;
    }
    // Contact force: unilateral (λ_z >= 0); typical ≈ the weight.
    x_lower_[L.lambda(k) + 2] = 0.0;
    x_typical_.segment(L.lambda(k), 3) << 20.0, 20.0, 140.0;
  }
  for (int i = 0; i < n; ++i) {
    x_lower_[L.qdPlus() + i] = -config.velocity_limit;
    x_upper_[L.qdPlus() + i] = config.velocity_limit;
  }
  x_lower_[L.impulse() + 2] = 0.0;
  x_typical_.segment(L.impulse(), 3) << 0.5, 0.5, 2.0;
  // Split joint powers: non-negative [W].
  for (int k = 0; k < L.nodes(); ++k) x_lower_.segment(L.powerPlus(k), 2 * L.power_slacks).setZero();

  // ---- Constraints, node by node.
  if (config.shin && !biped.has_shins) {
    throw InputError("hzd config: key 'shin': the model " + biped.model_file.string() +
                     " has no shin capsule in the feet's bodies");
  }
  const Eigen::Vector3d end = swingEnd();
  auto add = [&](std::unique_ptr<Block> b) { constraints_.push_back(std::move(b)); };
  for (int k = 0; k < L.nodes(); ++k) {
    const double tau = L.tau(k);
    const bool clear = k == L.intervals || (tau >= config.clearance_from - 1e-12 && tau <= config.clearance_to + 1e-12);
    add(std::make_unique<DynamicsConstraint>(biped, L, k));
    add(std::make_unique<StanceAccelerationConstraint>(biped, L, k));
    if (k == 0) add(std::make_unique<OutputConstraint>(biped, L, k));
    add(std::make_unique<OutputDynamicsConstraint>(biped, L, k, config.output_gain));
    add(std::make_unique<FrictionConstraint>("friction[" + std::to_string(k) + "]", L.lambda(k), config.friction));
    if (L.power_slacks) add(std::make_unique<PowerSplitConstraint>(biped, L, k));
    add(std::make_unique<SwingFootConstraint>(biped, L, k, clear ? config.swing_clearance : 0.0,
                                              config.min_foot_separation));
    if (const auto& a = config.touchdown_approach; a && tau >= a->phase - 1e-12 && k < L.last()) {
      add(std::make_unique<TouchdownApproachConstraint>(biped, L, k, end.head<2>(), a->phase, a->height, a->reach));
    }
    if (const auto& sh = config.shin) {
      add(std::make_unique<ShinConstraint>(biped, L, k, tau >= sh->lean_phase - 1e-12, sh->max_lean,
                                           sh->ground_clearance));
    }
    add(std::make_unique<ComTrackingConstraint>(biped, L, k, comReference(L.time(k)), config.com_flow_tolerance,
                                                config.com_height_tolerance));
  }
  for (int i = 0; i < L.intervals; ++i) add(std::make_unique<CollocationConstraint>(L, i));
  add(std::make_unique<ImpactConstraint>(biped, L));
  add(std::make_unique<FrictionConstraint>("impulse_friction", L.impulse(), config.friction));
  add(std::make_unique<RelabelConstraint>(biped, L));
  add(std::make_unique<TouchdownConstraint>(biped, L, end.x(), end.y(), config.touchdown_velocity,
                                                 config.touchdown_angle));
  add(std::make_unique<HlipPreImpactConstraint>(biped, L, target_));
  {
    const auto& names = biped.output_names;
    const auto it = std::find(names.begin(), names.end(), "swing_x");
    if (it != names.end()) {
      add(std::make_unique<SwingProgressConstraint>(L, static_cast<int>(it - names.begin()), vx_));
    }
  }

  for (const auto& c : constraints_) {
    row_offset_.push_back(rows_);
    rows_ += c->rows();
  }
  g_lower_.resize(rows_);
  g_upper_.resize(rows_);
  for (size_t b = 0; b < constraints_.size(); ++b) {
    g_lower_.segment(row_offset_[b], constraints_[b]->rows()) = constraints_[b]->lower;
    g_upper_.segment(row_offset_[b], constraints_[b]->rows()) = constraints_[b]->upper;
  }

  // ---- Cost.
  NodeCost::Weights w;
  w.torque = config.weight_torque;
  w.cot = config.weight_cot;
  w.distance = std::max(std::abs(vx) * config.period, config.cot_min_distance);
  w.smoothing = config.cot_smoothing;
  for (int k = 0; k < L.nodes(); ++k) costs_.push_back(std::make_unique<NodeCost>(biped, L, k, u_max_, w));
  posture_begin_ = costs_.size();
  if (config.weight_posture > 0) {
    for (int k = 0; k < L.nodes(); ++k) costs_.push_back(std::make_unique<PostureCost>(biped, L, k, config.weight_posture));
  }
}

Eigen::Vector3d GaitProblem::comReference(double t) const {
  const double T = config_.period;
  const Eigen::Vector2d x = hlip_.flow(target_[0], target_[1], t - T);
  const Eigen::Vector2d y = hlip_.flow(target_[2], target_[3], t - T);
  return {x[0], y[0], config_.z0};
}

Eigen::Vector3d GaitProblem::swingEnd() const {
  return {vx_ * config_.period, config_.vy * config_.period - config_.step_width, 0.0};
}

Eigen::Vector3d GaitProblem::swingStart() const {
  // The previous (right-stance) step is the mirror image: the left foot landed at
  // (vx T, −(vy T − W)) from the right one, so the right foot starts at minus that.
  const Eigen::Vector3d e = swingEnd();
  return {-e.x(), e.y(), 0.0};
}

Eigen::VectorXd GaitProblem::constraintValues(const Eigen::VectorXd& x) const {
  Eigen::VectorXd g(rows_), gb;
  for (size_t b = 0; b < constraints_.size(); ++b) {
    constraints_[b]->value(constraints_[b]->gather(x), gb);
    g.segment(row_offset_[b], gb.size()) = gb;
  }
  return g;
}

double GaitProblem::cost(const Eigen::VectorXd& x) const { return costOf(x, 0, costs_.size()); }

double GaitProblem::postureCost(const Eigen::VectorXd& x) const { return costOf(x, posture_begin_, costs_.size()); }

double GaitProblem::costOf(const Eigen::VectorXd& x, size_t begin, size_t end) const {
  double f = 0;
  Eigen::VectorXd gb;
  for (size_t b = begin; b < end; ++b) {
    costs_[b]->value(costs_[b]->gather(x), gb);
    f += gb[0];
  }
  return f;
}

GaitProblem::Violation GaitProblem::maxViolation(const Eigen::VectorXd& x) const {
  Violation v;
  Eigen::VectorXd gb;
  for (const auto& c : constraints_) {
    c->value(c->gather(x), gb);
    for (int r = 0; r < gb.size(); ++r) {
      const double e = std::max({c->lower[r] - gb[r], gb[r] - c->upper[r], 0.0});
      if (!(e <= v.value)) {  // also catches NaN
        v.value = std::isnan(e) ? kInf : e;
        v.where = c->name() + " row " + std::to_string(r);
      }
    }
  }
  for (int i = 0; i < x.size(); ++i) {
    const double e = std::max({x_lower_[i] - x[i], x[i] - x_upper_[i], 0.0});
    if (!(e <= v.value)) {
      v.value = std::isnan(e) ? kInf : e;
      v.where = "bounds[" + std::to_string(i) + "]";
    }
  }
  return v;
}

}  // namespace hzdhlip::hzd
