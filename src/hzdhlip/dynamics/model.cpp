// Building the rigid-body model from a MuJoCo model: links, coordinates, actuation (model.hpp).
#include "hzdhlip/dynamics/model.hpp"

#include <cmath>
#include <limits>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip::dyn {
namespace {

Eigen::Matrix3d quatToRot(const double* quat) {
  return Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
}

Eigen::Vector3d vec3(const double* v) { return {v[0], v[1], v[2]}; }

std::string nameOf(const mjModel* m, int type, int id, const std::string& fallback) {
  const char* s = mj_id2name(m, type, id);
  return (s && *s) ? std::string(s) : fallback;
}

// Mass properties accumulated per link: mass, first moment h = m c, inertia about the origin.
struct MassAccumulator {
  double mass = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();

  // Adds a body of mass m whose COM is at c with inertia Ic about its COM (link frame).
  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
    mass += m;
    h += m * c;
    inertia += Ic + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

// E(rpy): body-frame angular velocity = E * [roll_dot, pitch_dot, yaw_dot] for R = Rz Ry Rx.
Eigen::Matrix3d eulerRateMap(double roll, double pitch) {
  const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch), cp = std::cos(pitch);
  Eigen::Matrix3d E;
  E << 1, 0, -sp,
       0, cr, sr * cp,
       0, -sr, cr * cp;
  return E;
}

}  // namespace

Model buildModel(const mjModel* m) {
  Model model;
  model.n = m->nv;
  model.nq_mujoco = m->nq;
  model.nu = m->nu;
  model.gravity = vec3(m->opt.gravity);
  model.coordinate_names.resize(m->nv);
  model.body_frames.resize(m->nbody);
  model.body_frames[0].name = nameOf(m, mjOBJ_BODY, 0, "world");
  std::vector<MassAccumulator> mass;

  auto newLink = [&](int parent, int q_index) -> int {
    Link l;
    l.parent = parent;
    l.q_index = q_index;
    model.links.push_back(l);
    mass.emplace_back();
    return static_cast<int>(model.links.size()) - 1;
  };

  for (int b = 1; b < m->nbody; ++b) {
    const Frame& parent = model.body_frames[m->body_parentid[b]];
    // The body's pre-joint frame in its parent link's frame.
    const Eigen::Vector3d pos = parent.pos + parent.rot * vec3(m->body_pos + 3 * b);
    const Eigen::Matrix3d rot = parent.rot * quatToRot(m->body_quat + 4 * b);
    Frame frame{nameOf(m, mjOBJ_BODY, b, "body" + std::to_string(b)), parent.link, pos, rot};

    const int jnt0 = m->body_jntadr[b], njnt = m->body_jntnum[b];
    int link = parent.link;
    for (int k = 0; k < njnt; ++k) {
      const int j = jnt0 + k;
      const int type = m->jnt_type[j];
      const int dof = m->jnt_dofadr[j];
      const std::string jname = nameOf(m, mjOBJ_JOINT, j, "joint" + std::to_string(j));
      if (type == mjJNT_BALL) {
        throw InputError("model: joint '" + jname + "' is a ball joint; only free, slide and hinge joints are supported");
      }
      if (type == mjJNT_FREE) {
        if (njnt != 1 || parent.link != -1) {
          throw InputError("model: free joint '" + jname + "' must be the only joint of a body attached to the world");
        }
        if (model.base >= 0) {
          throw InputError("model: free joint '" + jname + "' is a second floating base; one is supported (the robot's)");
        }
        const std::string base = nameOf(m, mjOBJ_JOINT, j, "base");
        model.base = static_cast<int>(model.joints.size());
        model.joints.push_back({j, m->jnt_qposadr[j], dof, dof, true});
        // Three slides along the world axes, then yaw (z), pitch (y), roll (x) hinges.
        const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
        const char* suffix[6] = {"_x", "_y", "_z", "_roll", "_pitch", "_yaw"};
        for (int i = 0; i < 6; ++i) model.coordinate_names[dof + i] = base + suffix[i];
        for (int i = 0; i < 3; ++i) {
          link = newLink(link, dof + i);
          model.links[link].type = JointType::Slide;
          model.links[link].axis = axes[i];
        }
        for (int i = 2; i >= 0; --i) {
          link = newLink(link, dof + 3 + i);
          model.links[link].type = JointType::Hinge;
          model.links[link].axis = axes[i];
        }
        frame = Frame{frame.name, link, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
        continue;
      }
      const int parent_link = link;
      link = newLink(parent_link, dof);
      Link& l = model.links[link];
      l.type = (type == mjJNT_SLIDE) ? JointType::Slide : JointType::Hinge;
      l.axis = vec3(m->jnt_axis + 3 * j).normalized();
      l.anchor = vec3(m->jnt_pos + 3 * j);
      l.q_ref = m->qpos0[m->jnt_qposadr[j]];
      l.armature = m->dof_armature[dof];
      if (k == 0) {
        l.tree_pos = frame.pos;
        l.tree_rot = frame.rot;
      }
      model.coordinate_names[dof] = jname;
      model.joints.push_back({j, m->jnt_qposadr[j], dof, dof, false});
      frame = Frame{frame.name, link, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
    }
    model.body_frames[b] = frame;

    // Mass properties of the body, in the frame of the link it is attached to.
    const double mb = m->body_mass[b];
    if (mb > 0 && frame.link >= 0) {
      const Eigen::Matrix3d Ri = frame.rot * quatToRot(m->body_iquat + 4 * b);
      const Eigen::Vector3d c = frame.pos + frame.rot * vec3(m->body_ipos + 3 * b);
      const Eigen::Matrix3d Ic = Ri * vec3(m->body_inertia + 3 * b).asDiagonal() * Ri.transpose();
      mass[frame.link].add(mb, c, Ic);
    }
  }

  model.total_mass = 0;
  for (size_t i = 0; i < model.links.size(); ++i) {
    Link& l = model.links[i];
    l.mass = mass[i].mass;
    l.com = l.mass > 0 ? Eigen::Vector3d(mass[i].h / l.mass) : Eigen::Vector3d::Zero();
    l.inertia_origin = mass[i].inertia;
    model.total_mass += l.mass;
  }

  // Sites.
  model.site_frames.resize(m->nsite);
  for (int s = 0; s < m->nsite; ++s) {
    const Frame& bf = model.body_frames[m->site_bodyid[s]];
    model.site_frames[s] = Frame{nameOf(m, mjOBJ_SITE, s, "site" + std::to_string(s)), bf.link,
                                 bf.pos + bf.rot * vec3(m->site_pos + 3 * s),
                                 bf.rot * quatToRot(m->site_quat + 4 * s)};
  }

  // Actuation: joint transmissions only; generalized force = gear * actuator force.
  model.actuation = Eigen::MatrixXd::Zero(model.n, model.nu);
  model.torque_limit = Eigen::VectorXd::Constant(model.nu, std::numeric_limits<double>::infinity());
  model.actuator_names.resize(model.nu);
  for (int a = 0; a < m->nu; ++a) {
    const std::string aname = nameOf(m, mjOBJ_ACTUATOR, a, "actuator" + std::to_string(a));
    model.actuator_names[a] = aname;
    if (m->actuator_trntype[a] != mjTRN_JOINT) {
      throw InputError("model: actuator '" + aname + "' does not act on a joint; only joint transmissions are supported");
    }
    const int j = m->actuator_trnid[2 * a];
    if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_BALL) {
      throw InputError("model: actuator '" + aname + "' acts on a free or ball joint");
    }
    model.actuation(m->jnt_dofadr[j], a) = m->actuator_gear[6 * a];
    double limit = std::numeric_limits<double>::infinity();
    if (m->actuator_ctrllimited[a]) {
      limit = std::max(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1])) *
              std::abs(m->actuator_gainprm[mjNGAIN * a]);
    }
    if (m->actuator_forcelimited[a]) {
      limit = std::min(limit, std::max(std::abs(m->actuator_forcerange[2 * a]),
                                       std::abs(m->actuator_forcerange[2 * a + 1])));
    }
    model.torque_limit[a] = limit;
  }
  return model;
}

const Frame& Model::site(const std::string& name) const {
  for (const auto& f : site_frames) if (f.name == name) return f;
  throw InputError("model: no site named '" + name + "'");
}

const Frame& Model::body(const std::string& name) const {
  for (const auto& f : body_frames) if (f.name == name) return f;
  throw InputError("model: no body named '" + name + "'");
}

int Model::coordinate(const std::string& name) const {
  for (int i = 0; i < n; ++i) if (coordinate_names[i] == name) return i;
  throw InputError("model: no coordinate named '" + name + "'");
}

int Model::actuator(const std::string& name) const {
  for (int i = 0; i < nu; ++i) if (actuator_names[i] == name) return i;
  throw InputError("model: no actuator named '" + name + "'");
}

void toMujoco(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              double* qpos, double* qvel) {
  for (const auto& jm : model.joints) {
    const int i = jm.q_index;
    if (!jm.free) {
      qpos[jm.qpos_adr] = q[i];
      qvel[jm.dof_adr] = qd[i];
      continue;
    }
    const double roll = q[i + 3], pitch = q[i + 4], yaw = q[i + 5];
    const Eigen::Quaterniond quat = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
    for (int k = 0; k < 3; ++k) qpos[jm.qpos_adr + k] = q[i + k];
    qpos[jm.qpos_adr + 3] = quat.w();
    qpos[jm.qpos_adr + 4] = quat.x();
    qpos[jm.qpos_adr + 5] = quat.y();
    qpos[jm.qpos_adr + 6] = quat.z();
    const Eigen::Vector3d omega = eulerRateMap(roll, pitch) * qd.segment<3>(i + 3);
    for (int k = 0; k < 3; ++k) {
      qvel[jm.dof_adr + k] = qd[i + k];
      qvel[jm.dof_adr + 3 + k] = omega[k];
    }
  }
}

void fromMujoco(const Model& model, const double* qpos, const double* qvel,
                Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  q.resize(model.n);
  qd.resize(model.n);
  for (const auto& jm : model.joints) {
    const int i = jm.q_index;
    if (!jm.free) {
      q[i] = qpos[jm.qpos_adr];
      qd[i] = qvel[jm.dof_adr];
      continue;
    }
    const Eigen::Matrix3d R = quatToRot(qpos + jm.qpos_adr + 3);
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    for (int k = 0; k < 3; ++k) {
      q[i + k] = qpos[jm.qpos_adr + k];
      qd[i + k] = qvel[jm.dof_adr + k];
    }
    q[i + 3] = roll;
    q[i + 4] = pitch;
    q[i + 5] = yaw;
    const Eigen::Vector3d omega(qvel[jm.dof_adr + 3], qvel[jm.dof_adr + 4], qvel[jm.dof_adr + 5]);
    qd.segment<3>(i + 3) = eulerRateMap(roll, pitch).inverse() * omega;
  }
}

Eigen::MatrixXd velocityMap(const Model& model, const Eigen::VectorXd& q) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(model.n, model.n);
  for (const auto& jm : model.joints) {
    if (jm.free) T.block<3, 3>(jm.q_index + 3, jm.q_index + 3) = eulerRateMap(q[jm.q_index + 3], q[jm.q_index + 4]);
  }
  return T;
}

Eigen::VectorXd velocityMapDotTimesQd(const Model& model, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(model.n);
  for (const auto& jm : model.joints) {
    if (!jm.free) continue;
    const int i = jm.q_index + 3;
    const double r = q[i], p = q[i + 1], dr = qd[i], dp = qd[i + 1], dy = qd[i + 2];
    const double sr = std::sin(r), cr = std::cos(r), sp = std::sin(p), cp = std::cos(p);
    // d/dt(E(r, p)) * [dr, dp, dy]
    out[i] = -cp * dp * dy;
    out[i + 1] = -sr * dr * dp + (cr * cp * dr - sr * sp * dp) * dy;
    out[i + 2] = -cr * dr * dp + (-sr * cp * dr - cr * sp * dp) * dy;
  }
  return out;
}

}  // namespace hzdhlip::dyn
