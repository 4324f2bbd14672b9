// hzdhlip model: a summary of a MuJoCo model as the dynamics layer sees it.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "input_paths.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/mujoco_model.hpp"

namespace hzdhlip::app {
namespace {

RunFn setupModel(CLI::App& sub) {
  struct Opts {
    std::string model;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  o->model = defaultModelPath().string();
  sub.add_option("--model", o->model, "MuJoCo model (MJCF)")->capture_default_str();
  sub.add_flag("--json", o->json, "Print one JSON object on stdout");
  return [o]() {
    requireInputFile("--model", o->model);
    auto mj = loadMujocoModel(o->model);
    const dyn::Model model = dyn::buildModel(mj.get());
    // Standing posture: the keyframe "stand" if the model has one, else qpos0.
    auto d = makeData(mj.get());
    const int key = mj_name2id(mj.get(), mjOBJ_KEY, "stand");
    const std::string posture = key >= 0 ? "keyframe 'stand'" : "qpos0";
    if (key >= 0) {
      mj_resetDataKeyframe(mj.get(), d.get(), key);
    } else {
      mj_resetData(mj.get(), d.get());
    }
    Eigen::VectorXd q, qd;
    dyn::fromMujoco(model, d->qpos, d->qvel, q, qd);
    dyn::Data<double> data(model);
    dyn::forwardKinematics(model, data, q);
    const Eigen::Vector3d com = dyn::comPosition(model, data);

    nlohmann::json j;
    j["file"] = o->model;
    j["name"] = std::string(mj->names);  // MuJoCo 2.2 keeps the model name first in names
    j["nq"] = mj->nq;
    j["nv"] = mj->nv;
    j["nu"] = mj->nu;
    j["mass"] = model.total_mass;
    j["com_height_standing"] = com.z();
    j["standing_posture"] = posture;
    j["coordinates"] = model.coordinate_names;
    nlohmann::json joints = nlohmann::json::array(), lower = nlohmann::json::array(),
                   upper = nlohmann::json::array();
    for (const auto& jm : model.joints) {
      if (jm.free) continue;
      const int jid = jm.mj_joint;
      joints.push_back(model.coordinate_names[jm.q_index]);
      const bool lim = mj->jnt_limited[jid];
      lower.push_back(lim ? mj->jnt_range[2 * jid] : -std::numeric_limits<double>::infinity());
      upper.push_back(lim ? mj->jnt_range[2 * jid + 1] : std::numeric_limits<double>::infinity());
    }
    j["joints"] = joints;
    j["joint_lower"] = lower;
    j["joint_upper"] = upper;
    j["actuators"] = model.actuator_names;
    std::vector<double> tl(model.torque_limit.data(), model.torque_limit.data() + model.nu);
    j["torque_limit"] = tl;
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return kExitOk;
    }
    std::cout << "model " << j["name"].get<std::string>() << " (" << o->model << ")\n"
              << "  nq " << mj->nq << ", nv " << mj->nv << ", nu " << mj->nu << "\n"
              << std::fixed << std::setprecision(4) << "  total mass " << model.total_mass << " kg\n"
              << "  COM height " << com.z() << " m (" << posture << ")\n  joints:\n";
    for (size_t i = 0; i < joints.size(); ++i) {
      std::cout << "    " << std::left << std::setw(22) << joints[i].get<std::string>() << std::right
                << " [" << std::setw(8) << lower[i].get<double>() << ", " << std::setw(8)
                << upper[i].get<double>() << "] rad\n";
    }
    std::cout << "  actuators (torque bound):\n";
    for (int a = 0; a < model.nu; ++a) {
      std::cout << "    " << std::left << std::setw(22) << model.actuator_names[a] << std::right << " "
                << model.torque_limit[a] << " N m\n";
    }
    return kExitOk;
  };
}

RegisterCommand modelCommand{"model", "Summary of a MuJoCo model: sizes, mass, COM, joints, torque bounds", setupModel};

}  // namespace
}  // namespace hzdhlip::app
