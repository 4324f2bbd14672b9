// Python: the online controller. RobotState's q and qd are numpy views of the C++ vectors,
// so Controller.update(state, command) reads them in place and returns the torques.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"

namespace py = pybind11;

namespace hzdhlip::python {
namespace {

// The controller and what it refers to (it keeps references to the model and library).
struct PyController {
  std::shared_ptr<Robot> robot;
  std::shared_ptr<GaitLibrary> library;
  control::ControllerConfig config;
  std::unique_ptr<control::Controller> controller;

  PyController(std::shared_ptr<Robot> r, std::shared_ptr<GaitLibrary> l, const std::filesystem::path& file)
      : robot(std::move(r)), library(std::move(l)) {
    const std::filesystem::path f = !file.empty()                   ? file
                                    : !robot->config.controller.empty() ? robot->config.controller
                                                                        : control::defaultControllerConfigPath();
    config = control::loadControllerConfig(f);
    controller = std::make_unique<control::Controller>(robot->model, robot->config, *library, config);
  }
};

void checkState(const PyController& c, const control::RobotState& s) {
  const auto n = c.robot->model.n;
  if (s.q.size() != n || s.qd.size() != n) {
    throw InputError("RobotState: expected q and qd of size " + std::to_string(n) + ", got " +
                     std::to_string(s.q.size()) + " and " + std::to_string(s.qd.size()));
  }
}

py::dict statusDict(const control::ControllerStatus& s) {
  py::dict d;
  d["stance"] = std::string(sideName(s.stance));
  d["steps"] = s.steps;
  d["tau"] = s.tau;
  d["gait_vx"] = s.gait_vx;
  d["period"] = s.period;
  d["step"] = Eigen::Vector2d(s.step);
  d["step_nominal"] = Eigen::Vector2d(s.step_nominal);
  d["stance_foot"] = Eigen::Vector3d(s.stance_foot);
  d["heading"] = s.heading;
  d["command_clamped"] = s.command_clamped;
  d["command"] = s.command;  // what the tick acted on: within the bounds, the holds' corrections included
  d["uneven"] = s.uneven;
  d["safe_stop"] = s.safe_stop;
  d["ik_residual"] = s.ik_residual;
  return d;
}

}  // namespace

void bindControl(py::module_& m) {
  using control::Command;
  using control::RobotState;
  py::class_<RobotState>(m, "RobotState", "Time, q and qd (dynamics coordinates) and optional foot contacts")
      .def(py::init([](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
             RobotState s;
             s.t = t;
             s.q = q;
             s.qd = qd;
             return s;
           }),
           py::arg("t"), py::arg("q"), py::arg("qd"))
      .def_readwrite("t", &RobotState::t)
      .def_property(
          "q", [](RobotState& s) -> Eigen::VectorXd& { return s.q; },
          [](RobotState& s, const Eigen::Ref<const Eigen::VectorXd>& v) { s.q = v; },
          py::return_value_policy::reference_internal, "numpy view; assign or write s.q[:] = ...")
      .def_property(
          "qd", [](RobotState& s) -> Eigen::VectorXd& { return s.qd; },
          [](RobotState& s, const Eigen::Ref<const Eigen::VectorXd>& v) { s.qd = v; },
          py::return_value_policy::reference_internal)
      .def_readwrite("contact_known", &RobotState::contact_known)
      .def_property(
          "contact", [](const RobotState& s) { return py::make_tuple(s.contact[0], s.contact[1]); },
          [](RobotState& s, std::pair<bool, bool> c) {
            s.contact[0] = c.first;
            s.contact[1] = c.second;
            s.contact_known = true;
          },
          "(left, right); setting it sets contact_known");

  py::class_<Command>(m, "Command", "Velocity command in the heading frame")
      .def(py::init([](double vx, double vy, double yaw_rate) { return Command{vx, vy, yaw_rate}; }),
           py::arg("vx") = 0.0, py::arg("vy") = 0.0, py::arg("yaw_rate") = 0.0)
      .def_readwrite("vx", &Command::vx)
      .def_readwrite("vy", &Command::vy)
      .def_readwrite("yaw_rate", &Command::yaw_rate);

  py::class_<PyController>(m, "Controller", "The online controller (docs/controller.md)")
      .def(py::init<std::shared_ptr<Robot>, std::shared_ptr<GaitLibrary>, std::filesystem::path>(),
           py::arg("robot"), py::arg("library"), py::arg("config_file") = "",
           "config_file: controller settings (default: the robot file's, else the bundled ones)")
      .def(
          "reset",
          [](PyController& c, const RobotState& s) {
            checkState(c, s);
            c.controller->reset(s);
          },
          py::arg("state"), "Starts walking from state (the stance foot is the lower one)")
      .def(
          "update",
          [](PyController& c, const RobotState& s, const Command& cmd) {
            checkState(c, s);
            Eigen::VectorXd torque(c.robot->model.nu);
            c.controller->update(s, cmd, torque);
            return torque;
          },
          py::arg("state"), py::arg("command"), "One control tick: the actuator torques (nu)")
      .def_property_readonly("status", [](const PyController& c) { return statusDict(c.controller->status()); });
}

}  // namespace hzdhlip::python
