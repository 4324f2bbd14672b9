// Python: Robot (robot file + MuJoCo model + dynamics model) and MujocoSim, a bare MuJoCo
// simulation of it (stand, read the state, apply torques, step) to drive a Controller from
// Python.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "hzdhlip/sim/start.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace py = pybind11;

namespace hzdhlip::python {
namespace {

std::shared_ptr<Robot> loadRobot(const std::filesystem::path& robot_file, const std::filesystem::path& model_file) {
  auto r = std::make_shared<Robot>();
  r->config = loadRobotConfig(robot_file.empty() ? defaultRobotConfigPath() : robot_file);
  r->mj = loadMujocoModel(model_file.empty() ? r->config.model : model_file);
  r->model = dyn::buildModel(r->mj.get());
  return r;
}

// One MuJoCo simulation of a robot, stepped by the caller.
struct MujocoSim {
  std::shared_ptr<Robot> robot;
  MjDataPtr d;
  explicit MujocoSim(std::shared_ptr<Robot> r) : robot(std::move(r)), d(makeData(robot->mj.get())) {}
};

}  // namespace

void bindModel(py::module_& m) {
  m.def("data_dir", &dataDir, "The bundled data: $HZDHLIP_DATA, else share/hzdhlip of the installed package");
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", "A robot file, its MuJoCo model and the dynamics model")
      .def(py::init(&loadRobot), py::arg("robot_file") = "",
           py::arg("model_file") = "",
           "Loads the robot file (default: the bundled ADAM) and its MuJoCo model (or model_file)")
      .def_property_readonly("robot_file", [](const Robot& r) { return r.config.file; })
      .def_property_readonly("model_file", [](const Robot& r) { return r.config.model; })
      .def_property_readonly("n", [](const Robot& r) { return r.model.n; }, "number of coordinates (MuJoCo nv)")
      .def_property_readonly("nu", [](const Robot& r) { return r.model.nu; }, "number of actuators")
      .def_property_readonly("nq_mujoco", [](const Robot& r) { return r.model.nq_mujoco; })
      .def_property_readonly("total_mass", [](const Robot& r) { return r.model.total_mass; })
      .def_property_readonly("coordinate_names", [](const Robot& r) { return r.model.coordinate_names; })
      .def_property_readonly("actuator_names", [](const Robot& r) { return r.model.actuator_names; })
      .def("standing_posture", [](const Robot& r) { return standingPosture(r.model, r.config); },
           "The robot file's standing posture q (n)")
      .def(
          "to_mujoco",
          [](const Robot& r, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
            Eigen::VectorXd qpos(r.model.nq_mujoco), qvel(r.model.n);
            dyn::toMujoco(r.model, q, qd, qpos.data(), qvel.data());
            return py::make_tuple(qpos, qvel);
          },
          py::arg("q"), py::arg("qd"), "(qpos, qvel) of (q, qd)")
      .def(
          "from_mujoco",
          [](const Robot& r, const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
            if (qpos.size() != r.model.nq_mujoco || qvel.size() != r.model.n) {
              throw InputError("from_mujoco: expected qpos of size " + std::to_string(r.model.nq_mujoco) +
                               " and qvel of size " + std::to_string(r.model.n));
            }
            Eigen::VectorXd q(r.model.n), qd(r.model.n);
            dyn::fromMujoco(r.model, qpos.data(), qvel.data(), q, qd);
            return py::make_tuple(q, qd);
          },
          py::arg("qpos"), py::arg("qvel"), "(q, qd) of (qpos, qvel)");

  py::class_<MujocoSim>(m, "MujocoSim", "A bare MuJoCo simulation of a robot, stepped by the caller")
      .def(py::init<std::shared_ptr<Robot>>(), py::arg("robot"))
      .def(
          "start_standing",
          [](MujocoSim& s, double z0) { sim::startStanding(s.robot->mj.get(), s.d.get(), s.robot->model, s.robot->config, z0); },
          py::arg("z0"), "Stands the robot with its COM at height z0 above its feet")
      .def(
          "reset_keyframe",
          [](MujocoSim& s, const std::string& name) {
            const int key = mj_name2id(s.robot->mj.get(), mjOBJ_KEY, name.c_str());
            if (key < 0) throw InputError("reset_keyframe: the model has no keyframe '" + name + "'");
            mj_resetDataKeyframe(s.robot->mj.get(), s.d.get(), key);
            mj_forward(s.robot->mj.get(), s.d.get());
          },
          py::arg("name"), "Resets to one of the model's keyframes (ADAM: 'stand')")
      .def(
          "set_state",
          [](MujocoSim& s, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
            const auto n = s.robot->model.n;
            if (q.size() != n || qd.size() != n) throw InputError("set_state: expected q and qd of size " + std::to_string(n));
            dyn::toMujoco(s.robot->model, q, qd, s.d->qpos, s.d->qvel);
            mj_forward(s.robot->mj.get(), s.d.get());
          },
          py::arg("q"), py::arg("qd"), "Sets the state from (q, qd) in the dynamics model's coordinates")
      .def_property_readonly("time", [](const MujocoSim& s) { return s.d->time; })
      .def_property_readonly("timestep", [](const MujocoSim& s) { return s.robot->mj->opt.timestep; })
      .def(
          "state",
          [](const MujocoSim& s) {
            Eigen::VectorXd q(s.robot->model.n), qd(s.robot->model.n);
            dyn::fromMujoco(s.robot->model, s.d->qpos, s.d->qvel, q, qd);
            return py::make_tuple(q, qd);
          },
          "(q, qd) in the dynamics model's coordinates")
      .def(
          "body_position",
          [](const MujocoSim& s, const std::string& body) {
            const int id = mj_name2id(s.robot->mj.get(), mjOBJ_BODY, body.c_str());
            if (id < 0) throw InputError("body_position: no body '" + body + "'");
            return Eigen::Vector3d(s.d->xpos[3 * id], s.d->xpos[3 * id + 1], s.d->xpos[3 * id + 2]);
          },
          py::arg("body"), "World position of a body (after the last step)")
      .def(
          "step",
          [](MujocoSim& s, const Eigen::Ref<const Eigen::VectorXd>& torque) {
            const int nu = s.robot->mj->nu;
            if (torque.size() != nu) throw InputError("step: expected " + std::to_string(nu) + " torques");
            for (int a = 0; a < nu; ++a) s.d->ctrl[a] = torque[a];
            mj_step(s.robot->mj.get(), s.d.get());
          },
          py::arg("torque"), "Applies the actuator torques and advances one timestep");
}

}  // namespace hzdhlip::python
