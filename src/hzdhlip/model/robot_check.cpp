// The robot check (robot_check.hpp): one function per check, each appending its findings.
#include "hzdhlip/model/robot_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip {
namespace {

using Findings = std::vector<Finding>;

// What the checks share: the input, the file labels and the findings so far.
struct Ctx {
  const RobotCheckInput& in;
  const RobotConfig& robot;
  const mjModel* mj;
  std::string robot_file, model_file, controller_file, library_file;
  Findings out;

  void add(Severity s, const std::string& check, const std::string& file, const std::string& message,
           const std::string& fix) {
    out.push_back({s, check, file, message, fix});
  }
  void error(const std::string& check, const std::string& file, const std::string& message, const std::string& fix) {
    add(Severity::Error, check, file, message, fix);
  }
  void warning(const std::string& check, const std::string& file, const std::string& message, const std::string& fix) {
    add(Severity::Warning, check, file, message, fix);
  }
  bool errorsIn(const std::string& check) const {
    return std::any_of(out.begin(), out.end(), [&](const Finding& f) { return f.error() && f.check == check; });
  }
};

bool startsWith(const std::string& s, const std::string& p) { return !p.empty() && s.rfind(p, 0) == 0; }

std::string quoted(const std::vector<std::string>& names, size_t max = 12) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < max; ++i) s += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > max) s += " and " + std::to_string(names.size() - max) + " more";
  return s;
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string mjName(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n && *n ? n : "#" + std::to_string(id);
}

// The suffix of a coordinate name (the part after the left or right prefix; a central
// coordinate is its own suffix), and its side (-1: central).
std::string suffixOf(const std::string& name, const RobotConfig& r, int* side = nullptr) {
  if (side) *side = -1;
  if (startsWith(name, r.left_prefix)) {
    if (side) *side = 0;
    return name.substr(r.left_prefix.size());
  }
  if (startsWith(name, r.right_prefix)) {
    if (side) *side = 1;
    return name.substr(r.right_prefix.size());
  }
  return name;
}

// ---- base: one free joint; slide/hinge bases (planar robots) are not supported.
void checkBase(Ctx& c) {
  const mjModel* m = c.mj;
  std::vector<std::string> free, planar;
  for (int j = 0; j < m->njnt; ++j) {
    const int body = m->jnt_bodyid[j];
    if (m->jnt_type[j] == mjJNT_FREE) free.push_back(mjName(m, mjOBJ_JOINT, j));
    else if (m->body_parentid[body] == 0) planar.push_back(mjName(m, mjOBJ_JOINT, j));
  }
  if (free.empty()) {
    c.error("base", c.model_file,
            "the model has no free joint" +
                (planar.empty() ? std::string()
                                : " (its base moves on slide/hinge joints " + quoted(planar) + ": a planar robot)") +
                "; hzdhlip supports floating-base 3-D robots only",
            "give the robot's root body a <freejoint/> in place of its base joints (a planar model is not supported)");
  } else if (free.size() > 1) {
    c.error("base", c.model_file, "the model has " + std::to_string(free.size()) + " free joints " + quoted(free) +
                                      ", expected one (the robot's floating base)",
            "keep one free joint, on the robot's root body; weld or remove the other free bodies");
  } else if (!planar.empty()) {
    c.error("base", c.model_file, "joints " + quoted(planar) + " attach further bodies to the world besides the robot",
            "remove them: the scene must hold one robot on a free joint and static geoms");
  }
}

// ---- actuators: torque motors on joints, bounded, one per joint.
void checkActuators(Ctx& c) {
  const mjModel* m = c.mj;
  if (m->nu == 0) {
    c.error("actuators", c.model_file, "the model has no actuators",
            "add one <motor joint=\"J\" ctrllimited=\"true\" ctrlrange=\"-T T\"/> per actuated joint (T: its torque bound [N m])");
    return;
  }
  std::vector<std::string> position, velocity, other, unbounded, zero_gain, not_joint;
  std::map<int, std::vector<std::string>> by_joint;
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mjName(m, mjOBJ_ACTUATOR, a);
    if (m->actuator_trntype[a] != mjTRN_JOINT) {
      not_joint.push_back(name);
      continue;
    }
    by_joint[m->actuator_trnid[2 * a]].push_back(name);
    const double* bias = m->actuator_biasprm + mjNBIAS * a;
    const bool fixed = m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_dyntype[a] == mjDYN_NONE;
    const bool biased = m->actuator_biastype[a] != mjBIAS_NONE;
    if (fixed && biased && m->actuator_biastype[a] == mjBIAS_AFFINE && bias[1] != 0) {
      position.push_back(name + " (kp " + num(-bias[1]) + ")");
    } else if (fixed && biased && m->actuator_biastype[a] == mjBIAS_AFFINE && bias[2] != 0) {
      velocity.push_back(name + " (kv " + num(-bias[2]) + ")");
    } else if (!fixed || biased) {
      other.push_back(name);
    } else if (m->actuator_gainprm[mjNGAIN * a] == 0 || m->actuator_gear[6 * a] == 0) {
      zero_gain.push_back(name);
    } else if (!m->actuator_ctrllimited[a] && !m->actuator_forcelimited[a]) {
      unbounded.push_back(name);
    }
  }
  const std::string motor = "<motor joint=\"J\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-T T\"/>";
  const std::string why = ": hzdhlip sets joint torques, so every actuator must be a torque motor";
  if (!position.empty()) {
    c.error("actuators", c.model_file, std::to_string(position.size()) + " actuators are position servos " +
                                           quoted(position) + why,
            "remove them (keep one " + motor + " per joint)");
  }
  if (!velocity.empty()) {
    c.error("actuators", c.model_file, std::to_string(velocity.size()) + " actuators are velocity servos " +
                                           quoted(velocity) + why,
            "remove them (keep one " + motor + " per joint)");
  }
  if (!other.empty()) {
    c.error("actuators", c.model_file, "actuators " + quoted(other) +
                                           " have a gain, bias or activation dynamics other than a motor's (gaintype fixed, "
                                           "biastype none, dyntype none)" + why,
            "make each a " + motor);
  }
  if (!not_joint.empty()) {
    c.error("actuators", c.model_file, "actuators " + quoted(not_joint) + " do not act on a joint (tendon, site or body transmission)",
            "drive joints only: one " + motor + " per actuated joint");
  }
  if (!zero_gain.empty()) {
    c.error("actuators", c.model_file, "actuators " + quoted(zero_gain) + " have gear or gain 0", "set gear=\"1\"");
  }
  if (!unbounded.empty()) {
    c.error("actuators", c.model_file, "actuators " + quoted(unbounded) +
                                           " have no torque bound (neither ctrllimited nor forcelimited)",
            "add ctrllimited=\"true\" ctrlrange=\"-T T\" with the motor's torque bound T [N m]");
  }
  std::vector<std::string> shared;
  for (const auto& [j, names] : by_joint) {
    if (names.size() > 1) shared.push_back(mjName(m, mjOBJ_JOINT, j) + " (" + std::to_string(names.size()) + " actuators)");
  }
  if (!shared.empty()) {
    c.error("actuators", c.model_file, "joints " + quoted(shared) + " are driven by more than one actuator",
            "keep one torque motor per joint");
  }
}

// ---- torso: the body exists.
void checkTorso(Ctx& c) {
  const mjModel* m = c.mj;
  if (mj_name2id(m, mjOBJ_BODY, c.robot.torso_body.c_str()) >= 0) return;
  std::string root;
  for (int b = 1; b < m->nbody && root.empty(); ++b) if (m->body_parentid[b] == 0 && m->body_jntnum[b] > 0) root = mjName(m, mjOBJ_BODY, b);
  c.error("torso", c.robot_file, "torso_body '" + c.robot.torso_body + "': no body of that name in " + c.model_file,
          root.empty() ? "set torso_body to the robot's root body" : "set torso_body: " + root + " (the robot's root body)");
}

// ---- feet: sites and geoms exist, on two different bodies below the base.
void checkFeet(Ctx& c) {
  const mjModel* m = c.mj;
  int site_body[2] = {-1, -1};
  for (Side s : {Side::Left, Side::Right}) {
    const FootConfig& f = c.robot.foot(s);
    const std::string key = std::string("feet.") + sideName(s);
    const int site = mj_name2id(m, mjOBJ_SITE, f.site.c_str());
    const int geom = mj_name2id(m, mjOBJ_GEOM, f.geom.c_str());
    if (site < 0) {
      c.error("feet", c.robot_file, key + ".site '" + f.site + "': no site of that name in " + c.model_file,
              "add <site name=\"" + f.site + "\"/> at the " + sideName(s) + " foot's contact point, or name the site there");
    } else {
      site_body[static_cast<int>(s)] = m->site_bodyid[site];
      if (m->site_bodyid[site] == 0) {
        c.error("feet", c.robot_file, key + ".site '" + f.site + "' is on the world body, not on the robot",
                "put the site in the " + std::string(sideName(s)) + " shin (the body that carries the foot)");
      }
    }
    if (geom < 0) {
      c.error("feet", c.robot_file, key + ".geom '" + f.geom + "': no geom of that name in " + c.model_file,
              "name the " + std::string(sideName(s)) + " foot's contact geom (a small sphere at the foot point) '" + f.geom + "'");
    } else if (site >= 0 && m->geom_bodyid[geom] != m->site_bodyid[site]) {
      c.warning("feet", c.robot_file, key + ".geom '" + f.geom + "' is on body '" + mjName(m, mjOBJ_BODY, m->geom_bodyid[geom]) +
                                          "', its site on '" + mjName(m, mjOBJ_BODY, m->site_bodyid[site]) + "'",
                "put the foot's contact geom and site on the same body");
    }
  }
  if (site_body[0] >= 0 && c.robot.foot(Side::Left).site == c.robot.foot(Side::Right).site) {
    c.error("feet", c.robot_file, "feet.left.site and feet.right.site are the same site '" + c.robot.foot(Side::Left).site + "'",
            "name each foot's own site");
  }
}

// ---- negate: every entry names a coordinate's suffix.
void checkNegate(Ctx& c, const dyn::Model& model) {
  std::set<std::string> suffixes;
  for (const auto& n : model.coordinate_names) suffixes.insert(suffixOf(n, c.robot));
  std::vector<std::string> known;
  for (int i = 0; i < model.n; ++i) {
    int side = -1;
    const std::string s = suffixOf(model.coordinate_names[i], c.robot, &side);
    if (side == 0) known.push_back(s);
  }
  if (known.empty()) {  // no left coordinates: every joint's name
    for (const auto& jm : model.joints) if (!jm.free) known.push_back(model.coordinate_names[jm.q_index]);
  }
  for (const auto& e : c.robot.negate) {
    if (suffixes.count(e)) continue;
    c.error("negate", c.robot_file, "mirror.negate: '" + e + "' names no coordinate of " + c.model_file,
            "correct it to a joint-name suffix (after '" + c.robot.left_prefix + "' / '" + c.robot.right_prefix +
                "'; the model's: " + quoted(known, 30) + ") or remove it");
  }
}

// The world positions the mirror must reflect: both foot sites and every link's centre of mass.
std::vector<Eigen::Vector3d> mirrorPoints(const dyn::Model& model, dyn::Data<double>& d, const Eigen::VectorXd& q,
                                          const dyn::Frame& lf, const dyn::Frame& rf) {
  dyn::forwardKinematics(model, d, q);
  std::vector<Eigen::Vector3d> pts;
  for (size_t l = 0; l < model.links.size(); ++l) {
    if (model.links[l].mass > 0) pts.push_back(d.p[l] + d.R[l] * model.links[l].com);
  }
  pts.push_back(dyn::framePosition(d, lf));
  pts.push_back(dyn::framePosition(d, rf));
  return pts;
}

// Whether the robot at P q is the mirror image of the robot at q: every point of one has its
// reflection (y -> -y) among the points of the other, the feet exchanged.
bool reflects(const dyn::Model& model, dyn::Data<double>& d, const Eigen::MatrixXd& P, const Eigen::VectorXd& q,
              const dyn::Frame& lf, const dyn::Frame& rf) {
  constexpr double kTol = 1e-4;  // [m]: a wrong sign moves points by centimetres at 0.3 rad
  const auto a = mirrorPoints(model, d, q, lf, rf);
  const auto b = mirrorPoints(model, d, Eigen::VectorXd(P * q), lf, rf);
  const Eigen::Vector3d flip(1, -1, 1);
  const size_t nf = a.size() - 2;
  if ((b[nf] - flip.cwiseProduct(a[nf + 1])).norm() > kTol || (b[nf + 1] - flip.cwiseProduct(a[nf])).norm() > kTol) return false;
  for (size_t i = 0; i < nf; ++i) {
    const Eigen::Vector3d r = flip.cwiseProduct(a[i]);
    bool found = false;
    for (size_t k = 0; k < nf && !found; ++k) found = (b[k] - r).norm() <= kTol;
    if (!found) return false;
  }
  return true;
}

// ---- mirror: partners exist; left leg <-> right leg; an involution; reflects the robot.
void checkMirror(Ctx& c, const dyn::Model& model, const LegStructure& legs) {
  const RobotConfig& r = c.robot;
  if (r.left_prefix.empty() || r.right_prefix.empty() || r.left_prefix == r.right_prefix ||
      startsWith(r.left_prefix, r.right_prefix) || startsWith(r.right_prefix, r.left_prefix)) {
    c.error("mirror", c.robot_file, "mirror.left_prefix '" + r.left_prefix + "' and mirror.right_prefix '" + r.right_prefix +
                                        "' must be two non-empty prefixes, neither the start of the other",
            "set them to the prefixes the left and right joint names start with (e.g. left_ / right_)");
    return;
  }
  const int b = model.baseQ();
  std::vector<std::string> unpaired;
  for (int i = 0; i < model.n; ++i) {
    if (b >= 0 && i >= b && i < b + 6) continue;
    int side = -1;
    const std::string s = suffixOf(model.coordinate_names[i], r, &side);
    if (side < 0) continue;
    const std::string partner = (side == 0 ? r.right_prefix : r.left_prefix) + s;
    if (std::find(model.coordinate_names.begin(), model.coordinate_names.end(), partner) == model.coordinate_names.end()) {
      unpaired.push_back(model.coordinate_names[i] + " (no '" + partner + "')");
    }
  }
  if (!unpaired.empty()) {
    c.error("mirror", c.robot_file, "coordinates without a mirror partner: " + quoted(unpaired),
            "name left and right joints alike but for mirror.left_prefix '" + r.left_prefix + "' / mirror.right_prefix '" +
                r.right_prefix + "'");
    return;
  }
  const Eigen::MatrixXd P = mirrorMatrix(model, r);
  // The left leg's joints must map onto the right leg's (a leg mapped onto itself means the
  // prefixes do not describe the names, e.g. 'hip_L_pitch').
  std::vector<std::string> onto_self, astray;
  for (int qi : legs.chain[0]) {
    int j = -1;
    for (int k = 0; k < model.n; ++k) if (P(k, qi) != 0) j = k;
    const auto& right = legs.chain[1];
    if (j == qi) onto_self.push_back(model.coordinate_names[qi]);
    else if (std::find(right.begin(), right.end(), j) == right.end()) astray.push_back(model.coordinate_names[qi] + " -> " + model.coordinate_names[j]);
  }
  if (!onto_self.empty()) {
    c.error("mirror", c.robot_file, "the mirror maps the left leg's joints " + quoted(onto_self) +
                                        " onto themselves, not onto the right leg: their names do not start with "
                                        "mirror.left_prefix '" + r.left_prefix + "'",
            "set mirror.left_prefix / right_prefix to the prefixes the left and right joint names start with; names "
            "marked in the middle (like 'hip_L_pitch') cannot be mirrored: rename the joints (e.g. 'L_hip_pitch')");
    return;
  }
  if (!astray.empty()) {
    c.error("mirror", c.robot_file, "the mirror maps left-leg joints to joints outside the right leg: " + quoted(astray),
            "name each right-leg joint like its left partner, with mirror.right_prefix in place of mirror.left_prefix");
    return;
  }
  if ((P * P - Eigen::MatrixXd::Identity(model.n, model.n)).cwiseAbs().maxCoeff() != 0) {
    c.error("mirror", c.robot_file, "the mirror is not an involution (mirroring twice does not give the same posture)",
            "check that each left coordinate's partner has the left one as its partner");
    return;
  }
  if (b < 0 || legs.chain[0].empty() || legs.chain[1].empty()) return;
  // Reflection, one joint at a time from the standing posture: a joint whose mirror moves the
  // robot other than its mirror image has the wrong sign in mirror.negate.
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.n);
  try {
    q0 = standingPosture(model, r);
  } catch (const InputError&) {
  }
  q0 = 0.5 * (q0 + P * q0);  // a posture that is its own mirror image
  const dyn::Frame& lf = model.site(r.foot(Side::Left).site);
  const dyn::Frame& rf = model.site(r.foot(Side::Right).site);
  dyn::Data<double> d(model);
  std::vector<std::string> add, remove, other;
  std::set<std::string> seen;
  for (int i = 0; i < model.n; ++i) {
    if (i >= b && i < b + 6) continue;
    const std::string s = suffixOf(model.coordinate_names[i], r);
    if (seen.count(s)) continue;
    Eigen::VectorXd q = q0;
    q[i] += 0.3;
    if (reflects(model, d, P, q, lf, rf)) continue;
    seen.insert(s);
    int j = -1;
    for (int k = 0; k < model.n; ++k) if (P(k, i) != 0) j = k;
    Eigen::MatrixXd Q = P;
    Q(j, i) = -Q(j, i);
    Q(i, j) = j == i ? Q(j, i) : -Q(i, j);
    const bool negated = std::find(r.negate.begin(), r.negate.end(), s) != r.negate.end();
    if (reflects(model, d, Q, q, lf, rf)) (negated ? remove : add).push_back(s);
    else other.push_back(model.coordinate_names[i]);
  }
  if (!add.empty()) {
    c.error("mirror", c.robot_file, "the mirror does not reflect the robot: moving " + quoted(add) +
                                        " moves the mirrored joint the other way (its axis is mirrored with a sign change)",
            "add " + quoted(add) + " to mirror.negate");
  }
  if (!remove.empty()) {
    c.error("mirror", c.robot_file, "the mirror does not reflect the robot: " + quoted(remove) +
                                        " is in mirror.negate but its mirrored joint turns the same way",
            "remove " + quoted(remove) + " from mirror.negate");
  }
  if (!other.empty()) {
    c.error("mirror", c.model_file, "the model is not left/right symmetric at joints " + quoted(other) +
                                        ": no sign makes the mirrored joint move the robot as the mirror image",
            "make the right side the left side mirrored in y (body positions, axes and COMs); hzdhlip optimises one "
            "step and mirrors it");
  }
}

// ---- standing: named joints exist; inside the limits.
void checkStanding(Ctx& c, const dyn::Model& model) {
  const mjModel* m = c.mj;
  for (const auto& [name, value] : c.robot.standing_joints) {
    const auto it = std::find(model.coordinate_names.begin(), model.coordinate_names.end(), name);
    if (it == model.coordinate_names.end()) {
      c.error("standing", c.robot_file, "standing.joints: '" + name + "' names no joint of " + c.model_file,
              "use the model's joint names (hzdhlip model --model M lists them)");
      continue;
    }
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j >= 0 && m->jnt_limited[j] && (value < m->jnt_range[2 * j] || value > m->jnt_range[2 * j + 1])) {
      c.warning("standing", c.robot_file, "standing.joints." + name + " = " + num(value) + " is outside the joint's range [" +
                                              num(m->jnt_range[2 * j]) + ", " + num(m->jnt_range[2 * j + 1]) + "]",
                "choose a standing angle inside the range");
    }
  }
}

// ---- limits: the legs' joints have real limits.
void checkLimits(Ctx& c, const dyn::Model& model, const LegStructure& legs) {
  const mjModel* m = c.mj;
  std::vector<std::string> none, placeholder;
  for (const auto& chain : legs.chain) {
    for (int qi : chain) {
      for (const auto& jm : model.joints) {
        if (jm.free || jm.q_index != qi || m->jnt_type[jm.mj_joint] != mjJNT_HINGE) continue;
        const int j = jm.mj_joint;
        const std::string name = model.coordinate_names[qi];
        if (!m->jnt_limited[j]) none.push_back(name);
        else if (m->jnt_range[2 * j] <= -3.1 && m->jnt_range[2 * j + 1] >= 3.1) {
          placeholder.push_back(name + " [" + num(m->jnt_range[2 * j]) + ", " + num(m->jnt_range[2 * j + 1]) + "]");
        }
      }
    }
  }
  const std::string why = ": the gait optimiser keeps joints inside their ranges only, so a gait may twist them "
                          "anywhere (and solve, and fall in simulation)";
  if (!none.empty()) {
    c.warning("limits", c.model_file, "leg joints " + quoted(none) + " have no range" + why,
              "give each leg joint limited=\"true\" range=\"LO HI\" with the robot's real limits (from its URDF or data sheet)");
  }
  if (!placeholder.empty()) {
    c.warning("limits", c.model_file, "leg joints " + quoted(placeholder) + " have ±π ranges, which look like placeholders" + why,
              "set range=\"LO HI\" to the robot's real joint limits (a URDF's <limit lower upper>)");
  }
}

// ---- gains (controller): names match joints; what falls back to the default gain.
void checkGains(Ctx& c, const dyn::Model& model, const LegStructure& legs) {
  const control::ControllerConfig& cfg = *c.in.controller;
  const control::ControllerConfig defaults = control::defaultControllerConfig();
  const RobotConfig& r = c.robot;
  std::set<std::string> actuated;
  for (int a = 0; a < model.nu; ++a) {
    Eigen::Index qi;
    model.actuation.col(a).cwiseAbs().maxCoeff(&qi);
    actuated.insert(suffixOf(model.coordinate_names[qi], r));
  }
  for (const auto& [key, map, def] : {std::tuple{"joints.stance_gains", &cfg.stance_gains, &defaults.stance_gains},
                                      std::tuple{"joints.swing_gains", &cfg.swing_gains, &defaults.swing_gains}}) {
    std::vector<std::string> unmatched;
    for (const auto& [name, g] : *map) {
      if (actuated.count(name)) continue;
      const auto d = def->find(name);
      const bool is_default = d != def->end() && d->second.kp == g.kp && d->second.kd == g.kd;
      if (!is_default) unmatched.push_back(name);  // the built-in ADAM entries may go unused
    }
    if (!unmatched.empty()) {
      c.error("gains", c.controller_file, std::string(key) + ": " + quoted(unmatched) + " names no actuated joint of " +
                                              c.model_file + " (gains are keyed by the joint name after '" + r.left_prefix +
                                              "' / '" + r.right_prefix + "')",
              "use the suffixes of the model's leg joints: " + quoted(std::vector<std::string>(actuated.begin(), actuated.end()), 30));
    }
  }
  std::vector<std::string> fallback;
  for (int qi : legs.chain[0]) {
    const std::string s = suffixOf(model.coordinate_names[qi], r);
    if (!actuated.count(s)) continue;
    if (!cfg.stance_gains.count(s) || !cfg.swing_gains.count(s)) fallback.push_back(s);
  }
  if (!fallback.empty()) {
    c.warning("gains", c.controller_file, "leg joints " + quoted(fallback) +
                                              " have no gain in joints.stance_gains / swing_gains: they fall back to "
                                              "joints.default_gain [" + num(cfg.default_gain.kp) + ", " + num(cfg.default_gain.kd) +
                                              "] (meant for ADAM's arms)",
              "add them to joints.stance_gains and joints.swing_gains: {" + fallback.front() + ": [kp, kd]}");
  }
  const auto has = [&](const std::string& n) {
    return std::find(model.coordinate_names.begin(), model.coordinate_names.end(), n) != model.coordinate_names.end();
  };
  if (cfg.arm_yaw_gain != 0 && !has(r.left_prefix + cfg.arm_yaw_joint) && !has(r.right_prefix + cfg.arm_yaw_joint)) {
    c.warning("gains", c.controller_file, "yaw.arm_joint '" + cfg.arm_yaw_joint + "' names no joint ('" + r.left_prefix +
                                              cfg.arm_yaw_joint + "'): the arm swing against the torso's yaw (yaw.arm_gain " +
                                              num(cfg.arm_yaw_gain) + ") is off",
              "set yaw.arm_joint to an arm joint's suffix, or yaw.arm_gain: 0 for a robot without arms");
  }
  const std::string hy = r.hip_yaw_joint;
  if (!hy.empty() && (!has(r.left_prefix + hy) || !has(r.right_prefix + hy))) {
    c.warning("gains", c.robot_file, "hip_yaw_joint '" + hy + "': no joints '" + r.left_prefix + hy + "' / '" +
                                         r.right_prefix + hy + "' in " + c.model_file +
                                         ": the controller's hip-yaw handling (the stance hip's yaw at touchdown, the swing "
                                         "hip's yaw target when turning) is off; the robot turns by its other joints only",
              "set hip_yaw_joint to the suffix of the legs' yaw joints, or hip_yaw_joint: '' for legs without one");
  }
}

// ---- library: coordinates are the model's, in order; joint outputs exist.
void checkLibrary(Ctx& c, const dyn::Model& model) {
  const GaitLibrary& lib = *c.in.library;
  const std::string fix = "build a library for this model (hzdhlip library --robot ROBOT --vx MIN:STEP:MAX --out F) and "
                          "name it in the robot file (library: F) or with --library";
  if (lib.gaits.empty()) {
    c.error("library", c.library_file, "the gait library has no gaits", fix);
    return;
  }
  const Gait& g = lib.gaits.front();
  if (g.coordinates.size() != static_cast<size_t>(model.n)) {
    c.error("library", c.library_file, "the library's gaits have " + std::to_string(g.coordinates.size()) +
                                           " coordinates, the model " + c.model_file + " has " + std::to_string(model.n) +
                                           (lib.model.empty() ? "" : " (the library is for model '" + lib.model + "')"),
            fix);
    return;
  }
  for (int i = 0; i < model.n; ++i) {
    if (g.coordinates[i] != model.coordinate_names[i]) {
      c.error("library", c.library_file, "coordinate " + std::to_string(i) + " of the library is '" + g.coordinates[i] +
                                             "', of the model '" + model.coordinate_names[i] + "'",
              fix);
      return;
    }
  }
}

}  // namespace

std::string Finding::text() const { return file + ": " + message + " (fix: " + fix + ")"; }

const std::vector<std::string>& robotCheckNames() {
  static const std::vector<std::string> names = {"base",     "actuators", "torso",  "feet",  "model", "mirror",
                                                 "negate",   "standing",  "limits", "gains", "library"};
  return names;
}

LegStructure legStructure(const dyn::Model& model, const RobotConfig& robot) {
  LegStructure legs;
  const int b = model.baseQ();
  for (Side s : {Side::Left, Side::Right}) {
    const int k = static_cast<int>(s);
    const auto it = std::find_if(model.site_frames.begin(), model.site_frames.end(),
                                 [&](const dyn::Frame& f) { return f.name == robot.foot(s).site; });
    if (it == model.site_frames.end()) continue;
    for (int l = it->link; l >= 0; l = model.links[l].parent) {
      const int qi = model.links[l].q_index;
      if (b >= 0 && qi >= b && qi < b + 6) continue;
      legs.chain[k].insert(legs.chain[k].begin(), qi);
      if (model.actuation.row(qi).cwiseAbs().maxCoeff() > 0) ++legs.actuated[k];
    }
  }
  return legs;
}

std::vector<Finding> checkRobot(const RobotCheckInput& in) {
  if (!in.robot || !in.mj) throw std::invalid_argument("checkRobot: robot and mj are required");
  Ctx c{in, *in.robot, in.mj, {}, {}, {}, {}, {}};
  auto label = [](const std::string& l, const std::filesystem::path& p) { return l.empty() ? p.string() : l; };
  c.robot_file = label(in.robot_label, in.robot->file);
  c.model_file = label(in.model_label, in.robot->model);
  c.controller_file = label(in.controller_label, "controller settings");
  c.library_file = label(in.library_label, "gait library");
  // What MuJoCo's model says directly.
  checkBase(c);
  checkActuators(c);
  checkTorso(c);
  checkFeet(c);
  // What needs the dynamics layer's model.
  dyn::Model model;
  try {
    model = dyn::buildModel(in.mj);
  } catch (const InputError& e) {
    if (!c.errorsIn("actuators") && !c.errorsIn("base")) {
      c.error("model", c.model_file, e.what(), "use free, hinge and slide joints and joint motors only (docs/robot-config.md)");
    }
    return c.out;
  }
  const LegStructure legs = legStructure(model, *in.robot);
  if (!c.errorsIn("feet") && !legs.chain[0].empty() && !legs.chain[1].empty() && legs.chain[0] == legs.chain[1]) {
    c.error("feet", c.robot_file, "both foot sites are on the same leg",
            "put feet.left.site and feet.right.site on the two legs' last bodies");
  }
  checkNegate(c, model);
  checkStanding(c, model);
  // The legs are known only below a floating base and between two feet.
  const bool legs_known = !c.errorsIn("feet") && !c.errorsIn("base");
  if (legs_known) checkMirror(c, model, legs);
  if (legs_known) checkLimits(c, model, legs);
  if (in.controller && legs_known) checkGains(c, model, legs);
  if (in.library) checkLibrary(c, model);
  return c.out;
}

}  // namespace hzdhlip
