// The Python module's pieces: one bind function per layer (bind_*.cpp), called in this
// order by module.cpp, and the objects the bindings share.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::python {

// A robot: its robot file, the MuJoCo model it names and the dynamics model built from it.
struct Robot {
  RobotConfig config;
  MjModelPtr mj;
  dyn::Model model;
};

void bindErrors(pybind11::module_& m);
void bindModel(pybind11::module_& m);    // Robot, MujocoSim
void bindHlip(pybind11::module_& m);     // Hlip
void bindGait(pybind11::module_& m);     // Gait, GaitLibrary, blending
void bindControl(pybind11::module_& m);  // RobotState, Command, Controller
void bindHzd(pybind11::module_& m);      // HzdConfig, solve_gait
void bindSim(pybind11::module_& m);      // SimSetup, simulate, run_sweep

}  // namespace hzdhlip::python
