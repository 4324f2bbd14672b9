// Python: gait and gait-library files (read, write, outputs at a phase) and the convex blend
// of the nearest gaits.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/gait/bezier.hpp"
#include "hzdhlip/gait/gait.hpp"

namespace py = pybind11;

namespace hzdhlip::python {

void bindGait(py::module_& m) {
  py::class_<Gait, std::shared_ptr<Gait>>(m, "Gait", "One optimised step (docs/gait-format.md)")
      .def_readonly("model", &Gait::model)
      .def_readonly("coordinates", &Gait::coordinates)
      .def_readonly("actuators", &Gait::actuators)
      .def_readonly("vx", &Gait::vx)
      .def_readonly("vy", &Gait::vy)
      .def_readonly("period", &Gait::period)
      .def_readonly("step_width", &Gait::step_width)
      .def_readonly("z0", &Gait::z0)
      .def_readonly("stance", &Gait::stance)
      .def_property_readonly("solver_status", [](const Gait& g) { return g.solver.status; })
      .def_property_readonly("output_names",
                             [](const Gait& g) {
                               std::vector<std::string> names;
                               for (const auto& o : g.outputs) names.push_back(o.name);
                               return names;
                             })
      .def(
          "output", [](const Gait& g, const std::string& name, double tau) { return bezier(g.output(name).coeffs, tau); },
          py::arg("name"), py::arg("tau"), "One output at phase tau in [0, 1]")
      .def(
          "outputs",
          [](const Gait& g, double tau) {
            Eigen::VectorXd y(static_cast<Eigen::Index>(g.outputs.size()));
            for (size_t i = 0; i < g.outputs.size(); ++i) y[static_cast<Eigen::Index>(i)] = bezier(g.outputs[i].coeffs, tau);
            return y;
          },
          py::arg("tau"), "All outputs at phase tau, in output_names order")
      // Node trajectories: read-only views into the gait (no copy).
      .def_property_readonly("time", [](const Gait& g) -> const Eigen::VectorXd& { return g.time; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("q", [](const Gait& g) -> const Eigen::MatrixXd& { return g.q; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("qd", [](const Gait& g) -> const Eigen::MatrixXd& { return g.qd; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("torque", [](const Gait& g) -> const Eigen::MatrixXd& { return g.torque; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("com", [](const Gait& g) -> const Eigen::MatrixXd& { return g.com; },
                             py::return_value_policy::reference_internal)
      .def("save", [](const Gait& g, const std::filesystem::path& file) { saveGait(g, file); }, py::arg("file"));

  m.def("load_gait", [](const std::filesystem::path& file) { return std::make_shared<Gait>(loadGait(file)); },
        py::arg("file"), "Reads a gait file (.yaml or .json)");

  py::class_<GaitLibrary, std::shared_ptr<GaitLibrary>>(m, "GaitLibrary", "Gaits of one model, sorted by vx")
      .def_readonly("model", &GaitLibrary::model)
      .def_property_readonly("speeds",
                             [](const GaitLibrary& l) {
                               std::vector<double> v;
                               for (const auto& g : l.gaits) v.push_back(g.vx);
                               return v;
                             })
      .def("__len__", [](const GaitLibrary& l) { return l.gaits.size(); })
      .def(
          "__getitem__",
          [](const GaitLibrary& l, std::ptrdiff_t i) -> const Gait& {
            const auto n = static_cast<std::ptrdiff_t>(l.gaits.size());
            if (i < 0) i += n;
            if (i < 0 || i >= n) throw py::index_error("gait index out of range");
            return l.gaits[static_cast<size_t>(i)];
          },
          py::return_value_policy::reference_internal)
      .def(
          "blend_weights",
          [](const GaitLibrary& l, double vx) {
            const GaitBlend b = blendWeights(l, vx);
            py::dict d;
            d["lo"] = b.lo - l.gaits.data();
            d["hi"] = b.hi - l.gaits.data();
            d["w_hi"] = b.w_hi;
            d["clamped"] = b.clamped;
            return d;
          },
          py::arg("vx"), "The convex blend at vx: {lo, hi (gait indices), w_hi, clamped}")
      .def(
          "interpolate", [](const GaitLibrary& l, double vx) { return std::make_shared<Gait>(interpolate(l, vx)); },
          py::arg("vx"), "The blended gait at vx (vx clamped to the library's range)")
      .def("save", [](const GaitLibrary& l, const std::filesystem::path& file) { saveGaitLibrary(l, file); },
           py::arg("file"));

  m.def("load_gait_library",
        [](const std::filesystem::path& file) { return std::make_shared<GaitLibrary>(loadGaitLibrary(file)); },
        py::arg("file"), "Reads a gait-library file (.yaml or .json)");
}

}  // namespace hzdhlip::python
