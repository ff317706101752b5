// The parts of the module, each adding its classes and functions to it.
#pragma once

#include <pybind11/pybind11.h>

namespace glassbot::python {

void BindScenes(pybind11::module_& m);  // Scene, Renderer, Detector (module.cpp)
void BindSim(pybind11::module_& m);     // run_episode, sweeps, DatagenSampler (sim_bindings.cpp)

}  // namespace glassbot::python
