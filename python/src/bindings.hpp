// The parts of the aquasim module, each binding one concern (docs/python.md).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

namespace gdl::sim {
class Gait;
}

namespace aquasim {

namespace py = pybind11;

// aquasim.Error and the translation of gdl::Error / gdl::ParseError into it.
void bind_errors(py::module_& m);
// PlanarPose, GaitCommand, GaitView, StepPlan, Gait, make_gait and the
// planning helpers (advance, to_world, group_centre).
void bind_gaits(py::module_& m);
// aquasim.Simulation.
void bind_simulation(py::module_& m);

// A gait for a Simulation from an aquasim.Gait object (a Python subclass or
// make_gait's): it keeps the Python object alive as long as the simulation
// holds it. Throws py::type_error for anything else.
std::unique_ptr<gdl::sim::Gait> lend_gait(py::handle gait);

// The command line's message for an option value made a Python one: the
// options are named as Simulation's keywords ("--speed must ..." ->
// "speed must ...", "--world-unit m" -> "world_unit m").
std::string as_keywords(std::string message);

}  // namespace aquasim
