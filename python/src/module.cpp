// aquasim: the Aquarobot walking simulation (gdl_sim) as a Python module.
// docs/python.md describes it; python/tests/ pins it.
#include "bindings.hpp"

#include "gdl/version.hpp"

PYBIND11_MODULE(aquasim, m) {
    m.doc() =
        "The Aquarobot, a six-legged underwater walker (Goetz 1994), walking over a world of "
        "NPSGDL2 terrain and water: the simulation behind `aquasim --headless`, as a library.";
    m.attr("__version__") = gdl::version();
    aquasim::bind_errors(m);
    aquasim::bind_gaits(m);
    aquasim::bind_simulation(m);
}
