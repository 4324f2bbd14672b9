// Python: the H-LIP (step-to-step map, gains, orbits), as hzdhlip hlip reports it.
#include <pybind11/eigen.h>

#include "bindings.hpp"
#include "hzdhlip/hlip/hlip.hpp"

namespace py = pybind11;

namespace hzdhlip::python {
namespace {
py::dict stateDict(const HlipOrbitState& s) {
  py::dict d;
  d["p"] = s.p;
  d["v"] = s.v;
  d["u"] = s.u;
  return d;
}
}  // namespace

void bindHlip(py::module_& m) {
  py::class_<Hlip>(m, "Hlip", "The H-LIP: x[k+1] = A x[k] + B u[k], x = [p; v] pre-impact")
      .def(py::init([](double z0, double t_ssp, double t_dsp, double g) { return Hlip(HlipParams{z0, t_ssp, t_dsp, g}); }),
           py::arg("z0"), py::arg("t_ssp"), py::arg("t_dsp") = 0.0, py::arg("g") = 9.81)
      .def_property_readonly("z0", [](const Hlip& h) { return h.params().z0; })
      .def_property_readonly("t_ssp", [](const Hlip& h) { return h.params().t_ssp; })
      .def_property_readonly("t_dsp", [](const Hlip& h) { return h.params().t_dsp; })
      .def_property_readonly("g", [](const Hlip& h) { return h.params().g; })
      .def_property_readonly("lam", &Hlip::lambda, "sqrt(g / z0) [1/s]")
      .def_property_readonly("period", &Hlip::period, "T_S + T_D [s]")
      .def_property_readonly("A", &Hlip::A)
      .def_property_readonly("B", &Hlip::B)
      .def("sigma1", &Hlip::sigma1)
      .def("sigma2", &Hlip::sigma2)
      .def("deadbeat_gain", &Hlip::deadbeatGain)
      .def("lqr_gain", &Hlip::lqrGain, py::arg("Q"), py::arg("R"), py::arg("max_iterations") = 100000,
           py::arg("tol") = 1e-13)
      .def("closed_loop_eigenvalues", &Hlip::closedLoopEigenvalues, py::arg("K"),
           "|eig(A + B K)|")
      .def("orbit_p1", [](const Hlip& h, double vd) { return stateDict(h.orbitP1(vd)); }, py::arg("vd"),
           "Period-1 orbit {p, v, u} at mean velocity vd")
      .def(
          "orbit_p2",
          [](const Hlip& h, double vd, double width) {
            const HlipP2Orbit o = h.orbitP2(vd, width);
            py::dict d;
            d["left"] = stateDict(o.left);
            d["right"] = stateDict(o.right);
            return d;
          },
          py::arg("vd"), py::arg("width"), "Period-2 orbit {left: {p, v, u}, right: {...}}")
      .def("flow", &Hlip::flow, py::arg("p"), py::arg("v"), py::arg("t"), "(p, v) after time t of single support")
      .def("predict_pre_impact", &Hlip::predictPreImpact, py::arg("p"), py::arg("v"), py::arg("t_remaining"));
}

}  // namespace hzdhlip::python
