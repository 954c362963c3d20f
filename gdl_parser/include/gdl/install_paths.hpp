// Where a program finds what ships with it: the modules it loads
// (gdl/runtime_module.hpp) and the bundled models (the robot and its world).
//
// Three layouts are served, each without an environment variable:
// - the build tree: a program run from the build directory uses the modules
//   it was built with and the source tree's models/;
// - an install (`cmake --install build --prefix DIR`): DIR/bin/PROGRAM finds
//   DIR/LIBDIR/gdl/ and DIR/share/gdl/models/ relative to itself, so the tree
//   may be moved; code linked into a library installed elsewhere (the Python
//   module) finds them at the prefix it was configured for;
// - a program copied elsewhere with its modules copied beside it.
#pragma once

#include <string>
#include <vector>

namespace gdl {

// The directory of the program or shared library this code is linked into
// ("" when the loader cannot tell).
std::string own_directory();

// The directories to look for a module in, first to last: beside the
// program; then, from the build tree, the build's modules; else the
// installed modules (relative to the program, then at the configured
// prefix), then the build's.
std::vector<std::string> module_directories();

// The directory holding the bundled models/ (models/aquarobot/,
// models/terrain/, models/textures/): the source tree for a program in the
// build tree; else the installed data directory (relative to the program,
// then at the configured prefix) where it has the robot; else the source
// tree, which then names the missing file in the reader's error.
std::string bundled_data_root();

}  // namespace gdl
