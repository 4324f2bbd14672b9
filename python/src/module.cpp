// The Python module hzdhlip._hzdhlip (re-exported by the package hzdhlip): see docs/python.md.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "hzdhlip/version.hpp"

PYBIND11_MODULE(_hzdhlip, m) {
  m.doc() = "hzdhlip: HZD gaits, H-LIP stepping and the closed loop in MuJoCo";
  m.attr("__version__") = HZDHLIP_VERSION;
  using namespace hzdhlip::python;
  bindErrors(m);
  bindModel(m);
  bindHlip(m);
  bindGait(m);
  bindControl(m);
  bindHzd(m);
  bindSim(m);
}
