// Python: the closed loop in MuJoCo. simulate() runs one scenario (GIL released) and gives
// the metrics as `hzdhlip sim --json` names them; run_sweep() runs a sweep's cells.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>

#include "bindings.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/eval/run_outcome.hpp"
#include "hzdhlip/eval/sweep.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace py = pybind11;

namespace hzdhlip::python {
namespace {

py::dict metricsDict(const sim::SimResult& r) {
  py::dict d;
  d["fell"] = r.fell;
  if (r.fell) d["fall_reason"] = r.fall_reason;
  d["safe_stop"] = r.safe_stop;
  d["sim_time"] = r.sim_time;
  d["steps"] = r.steps;
  d["vx_rmse"] = r.vx_rmse;
  d["vy_rmse"] = r.vy_rmse;
  d["yaw_rate_rmse"] = r.yaw_rate_rmse;
  d["distance"] = r.distance;
  d["final_position"] = std::vector<double>{r.final_position.x(), r.final_position.y(), r.final_position.z()};
  d["max_foothold_height"] = r.max_foothold_height;
  py::list pushes;
  for (const auto& p : r.pushes) {
    py::dict e;
    e["t"] = p.t;
    e["recovered"] = p.recovered;
    e["recovery_steps"] = p.recovery_steps;
    e["peak_error_p"] = p.peak_error_p;
    e["peak_error_v"] = p.peak_error_v;
    pushes.append(e);
  }
  d["pushes"] = pushes;
  d["realtime_factor"] = r.realtime_factor;
  d["control_us_mean"] = r.control_us_mean;
  d["control_us_max"] = r.control_us_max;
  if (r.est_position_rms >= 0) {
    py::dict e;
    e["position_rms"] = r.est_position_rms;
    e["velocity_rms"] = r.est_velocity_rms;
    e["orientation_rms"] = r.est_orientation_rms;
    e["position_max"] = r.est_position_max;
    d["estimator"] = e;
  }
  return d;
}

py::list cellsList(const std::vector<eval::CellSummary>& rows) {
  py::list a;
  for (const auto& c : rows) {
    py::dict d;
    d["values"] = c.labels;
    d["runs"] = c.runs;
    d["successes"] = c.successes;
    d["success_rate"] = c.success_rate;
    d["falls"] = c.falls;
    d["errors"] = c.errors;
    d["mean_recovery_steps"] = c.mean_recovery_steps;
    d["max_recovery_steps"] = c.max_recovery_steps;
    d["max_foothold_height"] = c.max_foothold_height;
    d["fall_reasons"] = c.fall_reasons;
    a.append(d);
  }
  return a;
}

}  // namespace

void bindSim(py::module_& m) {
  using sim::SimSetup;
  py::class_<SimSetup, std::shared_ptr<SimSetup>>(m, "SimSetup",
                                                  "Model, robot, gait library and controller settings of a simulation")
      .def(py::init([](const std::filesystem::path& model, const std::filesystem::path& robot,
                       const std::filesystem::path& library, const std::filesystem::path& controller) {
             return std::make_shared<SimSetup>(sim::loadSimSetup(model, robot, library, controller));
           }),
           py::arg("model_file") = "", py::arg("robot_file") = "",
           py::arg("library_file") = "", py::arg("controller_file") = "",
           "Empty paths: the defaults of hzdhlip sim (the bundled ADAM, its library and controller)")
      .def_property_readonly("scene_file", [](const SimSetup& s) { return s.scene_file; });

  m.def(
      "_simulate",
      [](const SimSetup& setup, const std::filesystem::path& scenario_file, const std::filesystem::path& log) {
        const sim::Scenario sc = sim::loadScenario(scenario_file);
        sim::SimOptions opt;
        opt.log = log;
        sim::SimResult r;
        {
          py::gil_scoped_release release;
          r = sim::simulate(setup, sc, opt);
        }
        return metricsDict(r);
      },
      py::arg("setup"), py::arg("scenario_file"), py::arg("log") = "",
      "One scenario: the metrics dict (the CSV log to `log` if given); see hzdhlip.simulate");

  m.def(
      "run_sweep",
      [](const SimSetup& setup, const std::filesystem::path& sweep_file, int jobs) {
        if (jobs < 1) throw InputError("run_sweep: jobs: expected a positive number, got " + std::to_string(jobs));
        const eval::Sweep sweep = eval::loadSweep(sweep_file);
        const auto specs = eval::expand(sweep);
        for (const auto& s : specs) sim::parseScenario(s.scenario_yaml, s.scenario_name);  // fail before any run
        std::vector<eval::RunOutcome> outcomes;
        {
          py::gil_scoped_release release;
          outcomes = eval::runAll(
              specs, jobs,
              [&](const eval::RunSpec& spec) {
                return eval::simulateRun(setup, spec);
              },
              false);
        }
        py::dict d;
        d["runs"] = specs.size();
        std::vector<std::string> axes;
        for (const auto& a : sweep.axes) axes.push_back(a.name);
        d["axes"] = axes;
        d["cells"] = cellsList(eval::summarise(sweep, specs, outcomes));
        const auto groups = eval::summariseGroups(sweep, specs, outcomes);
        if (!groups.empty()) d["groups"] = cellsList(groups);
        return d;
      },
      py::arg("setup"), py::arg("sweep_file"), py::arg("jobs") = 1,
      "Runs a sweep (docs/scenario-format.md) in `jobs` worker processes: {runs, axes, cells, groups}");
}

}  // namespace hzdhlip::python
