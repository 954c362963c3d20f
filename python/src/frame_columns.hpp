// Simulation.frames(): the --csv log as columns. Each frame is written by the
// command line's own CSV writer (gdl::sim::append_csv_row) and read back, so
// the columns, their names and their values are the CSV's, whatever it holds.
#pragma once

#include "gdl/sim/simulation.hpp"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace aquasim {

// Column name -> numpy array, in the CSV's order: int64 where every value of
// the column is an integer in the text (the flags, feet_in_contact),
// float64 elsewhere (with no frames, as `sample`'s row would be). The
// collision columns are there when the simulation checks collisions, as in the
// command line's CSV. The text work runs with the GIL released.
// `extra_header` and `extra` (one a frame; `extra_sample` for no frames) are
// a follower's columns after the CSV's own, as the command line adds them.
pybind11::dict frame_columns(const std::vector<gdl::sim::FrameRecord>& frames,
                             const gdl::sim::FrameRecord& sample, bool collisions,
                             const std::string& extra_header = "",
                             const std::vector<std::string>& extra = {},
                             const std::string& extra_sample = "");

}  // namespace aquasim
