// Rigid-body algorithms on dyn::Model, templated on the scalar type S (double, or
// Eigen's AutoDiffScalar for exact derivatives: see autodiff.hpp).
//
// Shape of every algorithm (as in MuJoCo and Pinocchio): a constant Model, a
// preallocated Data<S> scratch pad that the algorithm writes, and inputs; nothing
// allocates once the Data exists.
//
// Spatial vectors are kept as pairs of 3-vectors in each link's own frame:
// motion (w, v) = angular velocity and velocity of the link origin; force (n, f) =
// moment about the link origin and force. Accelerations are spatial (Featherstone):
// the classical acceleration of a point r fixed in a link is av + aw x r + w x (v + w x r).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "hzdhlip/dynamics/model.hpp"

namespace hzdhlip::dyn {

template <typename S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S> using Mat3 = Eigen::Matrix<S, 3, 3>;
template <typename S> using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S> using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

template <typename S>
struct Data {
  explicit Data(const Model& model) { resize(model); }
  void resize(const Model& model) {
    const size_t nl = model.links.size();
    R.resize(nl); p.resize(nl); R_rel.resize(nl); r_rel.resize(nl);
    w.resize(nl); v.resize(nl); aw.resize(nl); av.resize(nl); fn.resize(nl); ff.resize(nl);
    Ic.resize(nl);
  }
  // Link poses in the world (after forwardKinematics).
  std::vector<Mat3<S>> R;
  std::vector<Vec3<S>> p;
  // Link pose in the parent link's frame: x_parent = R_rel x_link + r_rel.
  std::vector<Mat3<S>> R_rel;
  std::vector<Vec3<S>> r_rel;
  // Spatial velocity, acceleration and force of each link, in the link's frame.
  std::vector<Vec3<S>> w, v, aw, av, fn, ff;
  // Composite rigid-body inertias (CRBA), 6x6 in the link frame, ordering (w, v).
  std::vector<Eigen::Matrix<S, 6, 6>> Ic;
};

namespace detail {
template <typename S>
Mat3<S> skew(const Vec3<S>& a) {
  Mat3<S> m;
  m << S(0), -a[2], a[1], a[2], S(0), -a[0], -a[1], a[0], S(0);
  return m;
}

// Products of constant (double) model data with scalars of type S. With S an AD scalar,
// a double coefficient costs one scaling of the derivative vector instead of a full AD
// product, and zero coefficients (coordinate axes, sparse inertias) cost nothing.
template <typename S>
Mat3<S> mulConst(const Eigen::Matrix3d& A, const Mat3<S>& B) {
  Mat3<S> C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      S acc(0);
      for (int k = 0; k < 3; ++k) {
        if (A(i, k) != 0.0) acc += A(i, k) * B(k, j);
      }
      C(i, j) = acc;
    }
  }
  return C;
}

template <typename S>
Vec3<S> mulConst(const Eigen::Matrix3d& A, const Vec3<S>& b) {
  Vec3<S> c;
  for (int i = 0; i < 3; ++i) {
    S acc(0);
    for (int k = 0; k < 3; ++k) {
      if (A(i, k) != 0.0) acc += A(i, k) * b[k];
    }
    c[i] = acc;
  }
  return c;
}

// a * s for a constant vector a.
template <typename S>
Vec3<S> scaleConst(const Eigen::Vector3d& a, const S& s) {
  Vec3<S> c;
  for (int i = 0; i < 3; ++i) c[i] = a[i] != 0.0 ? S(a[i] * s) : S(0);
  return c;
}

// a x b for a constant vector a.
template <typename S>
Vec3<S> crossConst(const Eigen::Vector3d& a, const Vec3<S>& b) {
  return Vec3<S>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

// Rotation by angle t about the unit axis k (Rodrigues): I + sin t [k] + (1 - cos t) [k]^2.
template <typename S>
Mat3<S> axisRotation(const Eigen::Vector3d& k, const S& t) {
  using std::cos;
  using std::sin;
  Eigen::Matrix3d K;
  K << 0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0;
  const Eigen::Matrix3d K2 = K * K;
  const S st = sin(t), ct1 = S(1) - cos(t);
  Mat3<S> R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      S r(i == j ? 1.0 : 0.0);
      if (K(i, j) != 0.0) r += K(i, j) * st;
      if (K2(i, j) != 0.0) r += K2(i, j) * ct1;
      R(i, j) = r;
    }
  }
  return R;
}

// The joint's motion subspace S = (sw, sv) in the link frame.
inline void motionSubspace(const Link& l, Eigen::Vector3d& sw, Eigen::Vector3d& sv) {
  if (l.type == JointType::Hinge) {
    sw = l.axis;
    sv = l.anchor.cross(l.axis);  // velocity of the origin when rotating about the anchor
  } else {
    sw.setZero();
    sv = l.axis;
  }
}
}  // namespace detail

// Positions: link poses R, p and the relative transforms, for coordinates q (n).
template <typename S, typename Q>
void forwardKinematics(const Model& model, Data<S>& d, const Q& q) {
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    const S t = S(q[l.q_index]) - S(l.q_ref);
    Mat3<S> Rj;
    Vec3<S> offset;
    if (l.type == JointType::Hinge) {
      Rj = detail::axisRotation<S>(l.axis, t);
      if (l.anchor.isZero()) {
        offset.setZero();
      } else {
        // offset = a - Rj a: the origin moves when rotating about an anchor off the origin.
        for (int r = 0; r < 3; ++r) {
          S acc(l.anchor[r]);
          for (int k = 0; k < 3; ++k) {
            if (l.anchor[k] != 0.0) acc -= Rj(r, k) * l.anchor[k];
          }
          offset[r] = acc;
        }
      }
    } else {
      Rj.setIdentity();
      offset = detail::scaleConst<S>(l.axis, t);
    }
    d.R_rel[i] = detail::mulConst<S>(l.tree_rot, Rj);
    d.r_rel[i] = l.tree_pos.cast<S>() + detail::mulConst<S>(l.tree_rot, offset);
    if (l.parent < 0) {
      d.R[i] = d.R_rel[i];
      d.p[i] = d.r_rel[i];
    } else {
      d.R[i] = d.R[l.parent] * d.R_rel[i];
      d.p[i] = d.p[l.parent] + d.R[l.parent] * d.r_rel[i];
    }
  }
}

// Velocities (after forwardKinematics): w, v of every link for rates qd.
template <typename S, typename QD>
void forwardVelocity(const Model& model, Data<S>& d, const QD& qd) {
  Eigen::Vector3d sw, sv;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    detail::motionSubspace(l, sw, sv);
    const S rate = S(qd[l.q_index]);
    const Mat3<S> Rt = d.R_rel[i].transpose();
    if (l.parent < 0) {
      d.w[i].setZero();
      d.v[i].setZero();
    } else {
      d.w[i] = Rt * d.w[l.parent];
      d.v[i] = Rt * (d.v[l.parent] + d.w[l.parent].cross(d.r_rel[i]));
    }
    d.w[i] += detail::scaleConst<S>(sw, rate);
    d.v[i] += detail::scaleConst<S>(sv, rate);
  }
}

// Accelerations (after forwardVelocity): spatial aw, av of every link for qdd. With
// with_gravity, the world accelerates upward at -g (the RNEA trick), otherwise it is at rest.
template <typename S, typename QD, typename QDD>
void forwardAcceleration(const Model& model, Data<S>& d, const QD& qd, const QDD& qdd,
                         bool with_gravity) {
  Eigen::Vector3d sw, sv;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    detail::motionSubspace(l, sw, sv);
    const Mat3<S> Rt = d.R_rel[i].transpose();
    if (l.parent < 0) {
      d.aw[i].setZero();
      d.av[i] = with_gravity ? Vec3<S>(Rt * (-model.gravity).cast<S>()) : Vec3<S>::Zero();
    } else {
      d.aw[i] = Rt * d.aw[l.parent];
      d.av[i] = Rt * (d.av[l.parent] + d.aw[l.parent].cross(d.r_rel[i]));
    }
    const S rate = S(qd[l.q_index]), acc = S(qdd[l.q_index]);
    const Vec3<S> jw = detail::scaleConst<S>(sw, rate), jv = detail::scaleConst<S>(sv, rate);
    // a = X a_parent + S qdd + v x_m (S qd)
    d.aw[i] += detail::scaleConst<S>(sw, acc) + d.w[i].cross(jw);
    d.av[i] += detail::scaleConst<S>(sv, acc) + d.w[i].cross(jv) + d.v[i].cross(jw);
  }
}

// Inverse dynamics (recursive Newton-Euler): tau = D(q) qdd + H(q, qd), paper eq. (EL),
// including joint armature. Without gravity, H holds only the velocity terms.
// tau: n. Runs forwardKinematics/Velocity/Acceleration itself.
template <typename S, typename Q, typename QD, typename QDD, typename TAU>
void inverseDynamics(const Model& model, Data<S>& d, const Q& q, const QD& qd, const QDD& qdd,
                     TAU&& tau, bool with_gravity = true) {
  forwardKinematics(model, d, q);
  forwardVelocity(model, d, qd);
  forwardAcceleration(model, d, qd, qdd, with_gravity);
  const int nl = static_cast<int>(model.links.size());
  // Forward: f = I a + v x_f (I v).
  for (int i = 0; i < nl; ++i) {
    const Link& l = model.links[i];
    const double m = l.mass;
    const Eigen::Vector3d h = l.mass * l.com;
    const Eigen::Matrix3d& Io = l.inertia_origin;
    using detail::crossConst;
    using detail::mulConst;
    const Vec3<S> Iv_n = mulConst<S>(Io, d.w[i]) + crossConst<S>(h, d.v[i]);
    const Vec3<S> Iv_f = d.v[i] * m - crossConst<S>(h, d.w[i]);
    d.fn[i] = mulConst<S>(Io, d.aw[i]) + crossConst<S>(h, d.av[i]) + d.w[i].cross(Iv_n) + d.v[i].cross(Iv_f);
    d.ff[i] = d.av[i] * m - crossConst<S>(h, d.aw[i]) + d.w[i].cross(Iv_f);
  }
  // Backward: tau_i = S_i^T f_i, f_parent += X^T f.
  Eigen::Vector3d sw, sv;
  for (int i = nl - 1; i >= 0; --i) {
    const Link& l = model.links[i];
    detail::motionSubspace(l, sw, sv);
    S t(0);
    for (int k = 0; k < 3; ++k) {
      if (sw[k] != 0.0) t += sw[k] * d.fn[i][k];
      if (sv[k] != 0.0) t += sv[k] * d.ff[i][k];
    }
    if (l.armature != 0.0) t += l.armature * S(qdd[l.q_index]);
    tau[l.q_index] = t;
    if (l.parent >= 0) {
      const Vec3<S> f = d.R_rel[i] * d.ff[i];
      d.fn[l.parent] += d.R_rel[i] * d.fn[i] + d.r_rel[i].cross(f);
      d.ff[l.parent] += f;
    }
  }
}

// Mass matrix D(q) (composite rigid-body algorithm), n x n, including armature.
// Runs forwardKinematics itself.
template <typename S, typename Q>
void massMatrix(const Model& model, Data<S>& d, const Q& q, MatX<S>& D) {
  forwardKinematics(model, d, q);
  const int nl = static_cast<int>(model.links.size());
  D.setZero(model.n, model.n);
  for (int i = 0; i < nl; ++i) {
    const Link& l = model.links[i];
    const Mat3<S> hx = detail::skew<S>((l.mass * l.com).cast<S>());
    auto& I = d.Ic[i];
    I.template topLeftCorner<3, 3>() = l.inertia_origin.cast<S>();
    I.template topRightCorner<3, 3>() = hx;
    I.template bottomLeftCorner<3, 3>() = -hx;
    I.template bottomRightCorner<3, 3>() = Mat3<S>::Identity() * S(l.mass);
  }
  // X: motion transform parent -> link, [[R^T, 0], [-R^T [r], R^T]].
  auto motionX = [&](int i) {
    Eigen::Matrix<S, 6, 6> X;
    const Mat3<S> Rt = d.R_rel[i].transpose();
    X.template topLeftCorner<3, 3>() = Rt;
    X.template topRightCorner<3, 3>().setZero();
    X.template bottomLeftCorner<3, 3>() = -Rt * detail::skew<S>(d.r_rel[i]);
    X.template bottomRightCorner<3, 3>() = Rt;
    return X;
  };
  Eigen::Vector3d sw, sv;
  for (int i = nl - 1; i >= 0; --i) {
    const Link& l = model.links[i];
    const Eigen::Matrix<S, 6, 6> X = motionX(i);
    if (l.parent >= 0) d.Ic[l.parent] += X.transpose() * d.Ic[i] * X;
    detail::motionSubspace(l, sw, sv);
    Eigen::Matrix<S, 6, 1> Si;
    Si << sw.cast<S>(), sv.cast<S>();
    Eigen::Matrix<S, 6, 1> F = d.Ic[i] * Si;
    D(l.q_index, l.q_index) = Si.dot(F) + S(l.armature);
    int j = i;
    while (model.links[j].parent >= 0) {
      F = motionX(j).transpose() * F;
      j = model.links[j].parent;
      detail::motionSubspace(model.links[j], sw, sv);
      Eigen::Matrix<S, 6, 1> Sj;
      Sj << sw.cast<S>(), sv.cast<S>();
      D(l.q_index, model.links[j].q_index) = D(model.links[j].q_index, l.q_index) = Sj.dot(F);
    }
  }
}

// ---- Frames (after forwardKinematics / Velocity / Acceleration) --------------------------

template <typename S>
Vec3<S> framePosition(const Data<S>& d, const Frame& f) {
  if (f.link < 0) return f.pos.cast<S>();
  return d.p[f.link] + d.R[f.link] * f.pos.cast<S>();
}

template <typename S>
Mat3<S> frameRotation(const Data<S>& d, const Frame& f) {
  if (f.link < 0) return f.rot.cast<S>();
  return d.R[f.link] * f.rot.cast<S>();
}

// Velocity of the frame's origin, world coordinates.
template <typename S>
Vec3<S> frameVelocity(const Data<S>& d, const Frame& f) {
  if (f.link < 0) return Vec3<S>::Zero();
  const Vec3<S> r = f.pos.cast<S>();
  return d.R[f.link] * (d.v[f.link] + d.w[f.link].cross(r));
}

// Angular velocity of the frame, world coordinates.
template <typename S>
Vec3<S> frameAngularVelocity(const Data<S>& d, const Frame& f) {
  if (f.link < 0) return Vec3<S>::Zero();
  return d.R[f.link] * d.w[f.link];
}

// Classical acceleration of the frame's origin, world coordinates (= J qdd + Jdot qd when
// forwardAcceleration ran without gravity).
template <typename S>
Vec3<S> frameAcceleration(const Data<S>& d, const Frame& f) {
  if (f.link < 0) return Vec3<S>::Zero();
  const int i = f.link;
  const Vec3<S> r = f.pos.cast<S>();
  return d.R[i] * (d.av[i] + d.aw[i].cross(r) + d.w[i].cross(d.v[i] + d.w[i].cross(r)));
}

// ---- Centre of mass ------------------------------------------------------------------------

template <typename S>
Vec3<S> comPosition(const Model& model, const Data<S>& d) {
  Vec3<S> c = Vec3<S>::Zero();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (l.mass > 0) c += S(l.mass) * (d.p[i] + d.R[i] * l.com.cast<S>());
  }
  return c / S(model.total_mass);
}

template <typename S>
Vec3<S> comVelocity(const Model& model, const Data<S>& d) {
  Vec3<S> c = Vec3<S>::Zero();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (l.mass > 0) c += S(l.mass) * (d.R[i] * (d.v[i] + d.w[i].cross(l.com.cast<S>())));
  }
  return c / S(model.total_mass);
}

// Angular momentum of the whole robot about the world point `o`, world coordinates (after
// forwardKinematics and forwardVelocity): Σ_i R_i (I_o,i ω_i + m_i c_i × v_i) + (p_i − o) ×
// m_i ċ_i, with I_o,i the inertia about link i's origin, c_i its COM (link frame), v_i, ω_i the
// velocity of its origin and its angular velocity (link frame) and ċ_i its COM's velocity.
template <typename S>
Vec3<S> angularMomentum(const Model& model, const Data<S>& d, const Vec3<S>& o) {
  Vec3<S> h = Vec3<S>::Zero();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (l.mass <= 0) continue;
    const Vec3<S> c = l.com.cast<S>();
    const Vec3<S> h_origin = detail::mulConst(l.inertia_origin, d.w[i]) + S(l.mass) * c.cross(d.v[i]);
    const Vec3<S> p_com_dot = d.R[i] * (d.v[i] + d.w[i].cross(c));
    h += d.R[i] * h_origin + (d.p[i] - o).cross(S(l.mass) * p_com_dot);
  }
  return h;
}

// Classical COM acceleration (= J_com qdd + Jdot_com qd without gravity).
template <typename S>
Vec3<S> comAcceleration(const Model& model, const Data<S>& d) {
  Vec3<S> c = Vec3<S>::Zero();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (l.mass <= 0) continue;
    const Vec3<S> r = l.com.cast<S>();
    c += S(l.mass) * (d.R[i] * (d.av[i] + d.aw[i].cross(r) + d.w[i].cross(d.v[i] + d.w[i].cross(r))));
  }
  return c / S(model.total_mass);
}

// ---- Jacobians (after forwardKinematics), world coordinates --------------------------------

// Adds to Jp (3 x n) the position Jacobian of the point `point` (world) fixed to `link`, times
// `weight`; and to Jr (3 x n, may be null) the rotational Jacobian of that link.
template <typename S>
void addPointJacobian(const Model& model, const Data<S>& d, int link, const Vec3<S>& point,
                      const S& weight, MatX<S>& Jp, MatX<S>* Jr) {
  for (int i = link; i >= 0; i = model.links[i].parent) {
    const Link& l = model.links[i];
    const Vec3<S> axis = d.R[i] * l.axis.cast<S>();
    if (l.type == JointType::Hinge) {
      const Vec3<S> anchor = d.p[i] + d.R[i] * l.anchor.cast<S>();
      Jp.col(l.q_index) += weight * axis.cross(point - anchor);
      if (Jr) Jr->col(l.q_index) += weight * axis;
    } else {
      Jp.col(l.q_index) += weight * axis;
    }
  }
}

// Position (3 x n) and rotational (3 x n) Jacobians of a frame: v = Jp qd, omega = Jr qd.
template <typename S>
void frameJacobian(const Model& model, const Data<S>& d, const Frame& f, MatX<S>& Jp, MatX<S>& Jr) {
  Jp.setZero(3, model.n);
  Jr.setZero(3, model.n);
  if (f.link >= 0) addPointJacobian(model, d, f.link, framePosition(d, f), S(1), Jp, &Jr);
}

// COM Jacobian (3 x n): comVelocity = Jc qd.
template <typename S>
void comJacobian(const Model& model, const Data<S>& d, MatX<S>& Jc) {
  Jc.setZero(3, model.n);
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    if (l.mass <= 0) continue;
    const Vec3<S> c = d.p[i] + d.R[i] * l.com.cast<S>();
    addPointJacobian(model, d, static_cast<int>(i), c, S(l.mass / model.total_mass), Jc,
                     static_cast<MatX<S>*>(nullptr));
  }
}

}  // namespace hzdhlip::dyn
