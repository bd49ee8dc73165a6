// buoysim.sweep, buoysim.render, buoysim.figures and buoysim.export_vtk: the CLI's sweeps,
// videos, figures and ParaView files from Python.
#pragma once

#include <pybind11/pybind11.h>

namespace buoysim::python {

void bindStudy(pybind11::module_& module);

}  // namespace buoysim::python
