// The online controller: the Controller class holds a ControllerModel (constant after
// construction) and a ControllerData (status, walking state, scratch); update() runs the
// stages of controller_stages.hpp in order, each a function of (model, data, inputs).
// How it works and what each key does: docs/controller.md.
#include "hzdhlip/control/controller.hpp"

#include <cmath>

#include "hzdhlip/control/controller_model.hpp"
#include "hzdhlip/control/controller_stages.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::control {

struct Controller::Impl {
  ControllerModel m;
  ControllerData d;
  Impl(const dyn::Model& model, const RobotConfig& r, const GaitLibrary& l, const ControllerConfig& c)
      : m(model, r, l, c), d(m) {}
};

Controller::Controller(const dyn::Model& model, const RobotConfig& robot, const GaitLibrary& library,
                       const ControllerConfig& config)
    : impl_(std::make_unique<Impl>(model, robot, library, config)) {}

Controller::~Controller() = default;

const ControllerStatus& Controller::status() const { return impl_->d.st; }
const Eigen::VectorXd& Controller::targetPositions() const { return impl_->d.q_ik; }
const Eigen::VectorXd& Controller::targetVelocities() const { return impl_->d.qd_ik; }

void Controller::reset(const RobotState& s) {
  const ControllerModel& m = impl_->m;
  ControllerData& d = impl_->d;
  if (s.q.size() != m.n || s.qd.size() != m.n) {
    throw InputError("Controller::reset: expected q and qd of size n = " + std::to_string(m.n) + ", got " +
                     std::to_string(s.q.size()) + " and " + std::to_string(s.qd.size()));
  }
  d.st = ControllerStatus{};
  d.step_bias.setZero();
  d.started = true;
  d.t_prev = s.t;
  d.new_step = true;
  d.retimed = false;
  d.capture_next = d.capture_now = d.saturated = d.saturated_prev = false;
  d.warned_clamp = false;
  d.com_z_jump = d.swing_z_jump = 0;
  d.uneven_left = m.cfg.uneven_steps == 0 ? 1 : 0;  // steps 0: uneven everywhere
  d.st.uneven = d.uneven();
  d.have_com_z_ref = false;
  d.q_ik = s.q;
  d.qd_ik.setZero();
  if (!s.q.allFinite() || !s.qd.allFinite() || !std::isfinite(s.t)) {
    d.st.safe_stop = true;
    return;
  }
  dyn::forwardKinematics(m.model, d.kin, s.q);
  const Eigen::Vector3d pl = dyn::framePosition(d.kin, *m.foot[0]);
  const Eigen::Vector3d pr = dyn::framePosition(d.kin, *m.foot[1]);
  // Stance: the foot in contact, else the lower one (left on a tie within 1 mm).
  Side stance = pr.z() < pl.z() - 1e-3 ? Side::Right : Side::Left;
  if (s.contact_known && s.contact[0] != s.contact[1]) stance = s.contact[0] ? Side::Left : Side::Right;
  d.st.stance = stance;
  d.st.t_step_start = s.t;
  d.st.heading = s.q[m.base + 5];
  d.heading_td = d.st.heading;
  d.course = d.st.heading;
  d.path = 0.5 * (pl + pr).head<2>();
  d.cross_track = 0;
  const Eigen::Vector3d& pst = stance == Side::Left ? pl : pr;
  const Eigen::Vector3d& psw = stance == Side::Left ? pr : pl;
  d.swing_start = rot2(d.st.heading).transpose() * (psw - pst).head<2>();
  const int hy = m.hip_yaw[static_cast<int>(stance)];
  d.stance_yaw_td = hy >= 0 ? s.q[hy] : 0.0;
  d.st.stance_foot = pst;
}

void Controller::update(const RobotState& s, const Command& cmd, Eigen::Ref<Eigen::VectorXd> torque) {
  const ControllerModel& m = impl_->m;
  ControllerData& d = impl_->d;
  if (torque.size() != m.nu) {
    throw InputError("Controller::update: expected a torque vector of size nu = " + std::to_string(m.nu) +
                     ", got " + std::to_string(torque.size()));
  }
  // Bad input: a safe stop (damping only), latched until reset().
  const bool finite = s.q.size() == m.n && s.qd.size() == m.n && s.q.allFinite() && s.qd.allFinite() &&
                      std::isfinite(s.t) && std::isfinite(cmd.vx) && std::isfinite(cmd.vy) &&
                      std::isfinite(cmd.yaw_rate);
  if (!finite || d.st.safe_stop) return stageSafeStop(m, d, s, torque);
  if (!d.started) reset(s);

  stageHeading(m, d, s, cmd);    // heading frame and command bounds
  stageGaitBlend(m, d);          // the gait for the commanded speed
  stageMeasure(m, d, s);         // feet, COM and its velocity
  stageTouchdown(m, d, s);       // stance switch
  stageHlipState(m, d);          // H-LIP state z_R relative to the stance foot
  stageStepping(m, d, s);        // H-LIP step lengths ℓ_R, filtered and bounded
  stageSwingFoot(m, d);          // swing-foot reference
  stageTaskTargets(m, d, s);     // IK targets and rates
  stageJointTargets(m, d, s);    // joint targets from the IK
  if (!d.q_ik.allFinite() || !d.qd_ik.allFinite()) return stageSafeStop(m, d, s, torque);
  stageTorques(m, d, s, torque);  // gravity feedforward + joint PD
}

}  // namespace hzdhlip::control
