// Python: HZD gait optimisation. solve_gait releases the GIL during the solve and calls the
// progress callback (with the GIL) once per IPOPT iteration; returning False stops it.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/hzd/config.hpp"
#include "hzdhlip/hzd/initial_guess.hpp"
#include "hzdhlip/hzd/problem.hpp"
#include "hzdhlip/hzd/robot.hpp"
#include "hzdhlip/hzd/solver.hpp"

namespace py = pybind11;

namespace hzdhlip::python {

void bindHzd(py::module_& m) {
  using hzd::HzdConfig;
  // The options of docs/hzd.md; the bundled defaults come from load_hzd_config().
  py::class_<HzdConfig>(m, "HzdConfig", "Gait optimiser options (docs/hzd.md)")
      .def(py::init<>())
      .def_readwrite("intervals", &HzdConfig::intervals)
      .def_readwrite("bezier_degree", &HzdConfig::bezier_degree)
      .def_readwrite("coarse_intervals", &HzdConfig::coarse_intervals)
      .def_readwrite("coarse_bezier_degree", &HzdConfig::coarse_bezier_degree)
      .def_readwrite("period", &HzdConfig::period)
      .def_readwrite("step_width", &HzdConfig::step_width)
      .def_readwrite("z0", &HzdConfig::z0)
      .def_readwrite("vy", &HzdConfig::vy)
      .def_readwrite("swing_clearance", &HzdConfig::swing_clearance)
      .def_readwrite("friction", &HzdConfig::friction)
      .def_readwrite("torque_limit", &HzdConfig::torque_limit)
      .def_readwrite("max_iterations", &HzdConfig::max_iterations)
      .def_readwrite("tolerance", &HzdConfig::tolerance)
      .def_readwrite("max_seconds", &HzdConfig::max_seconds)
      .def_readwrite("cot_smoothing", &HzdConfig::cot_smoothing)
      .def_readwrite("warm_mu_init", &HzdConfig::warm_mu_init)
      .def_readwrite("init_mu_init", &HzdConfig::init_mu_init)
      .def_readwrite("warm_mu_strategy", &HzdConfig::warm_mu_strategy)
      .def_readwrite("print_progress", &HzdConfig::print_progress)
      .def_readwrite("ipopt", &HzdConfig::ipopt);
  m.def(
      "load_hzd_config", [](const std::filesystem::path& f) { return hzd::loadHzdConfig(f.empty() ? hzd::defaultHzdConfigPath() : f); },
      py::arg("file") = "", "Reads optimiser options (default: the bundled data/hzd/default.yaml)");

  m.def(
      "solve_gait",
      [](double vx, const HzdConfig& config, const std::filesystem::path& robot_file, const Gait* init,
         const std::function<py::object(py::dict)>& progress) {
        config.validate();
        const hzd::Biped biped = hzd::loadBiped(robot_file.empty() ? defaultRobotConfigPath() : robot_file);
        const hzd::GaitProblem problem(biped, config, vx);
        hzd::SolveOptions so;
        if (init) {
          hzd::checkInitGait(problem, *init);
          so.init_gait = init;
        }
        // An exception in the callback stops the solve and is raised after it.
        std::exception_ptr callback_error;
        if (progress) {
          so.progress = [&progress, &callback_error](const hzd::IterationInfo& it) {
            py::gil_scoped_acquire gil;
            try {
            py::dict d;
            d["iteration"] = it.iteration;
            d["objective"] = it.objective;
            d["inf_pr"] = it.inf_pr;
            d["inf_du"] = it.inf_du;
            d["mu"] = it.mu;
            d["seconds"] = it.seconds;
            const py::object go = progress(d);
            return go.is_none() || go.cast<bool>();
            } catch (...) {
              callback_error = std::current_exception();
              return false;
            }
          };
        }
        hzd::GaitSolution s;
        {
          py::gil_scoped_release release;
          s = hzd::solveGait(problem, so);
        }
        if (callback_error) std::rethrow_exception(callback_error);
        py::dict r;
        r["status"] = s.status;
        r["ipopt_status"] = s.ipopt_status;
        r["success"] = s.success;
        r["iterations"] = s.iterations;
        r["coarse_iterations"] = s.coarse_iterations;
        r["seconds"] = s.seconds;
        r["constraint_violation"] = s.constraint_violation;
        r["violation_where"] = s.violation_where;
        r["cost"] = s.cost;
        r["gait"] = s.success ? py::cast(std::make_shared<Gait>(hzd::toGait(problem, s))) : py::none();
        return r;
      },
      py::arg("vx"), py::arg("config"), py::arg("robot_file") = "", py::arg("init") = nullptr,
      py::arg("progress") = nullptr,
      "One HZD gait at speed vx: {status, success, iterations, ..., gait (None unless solved)}.\n"
      "progress(info: dict) is called per iteration; returning False stops the solve (None continues).");
}

}  // namespace hzdhlip::python
