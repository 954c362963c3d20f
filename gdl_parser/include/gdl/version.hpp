// The toolchain's version: the CMake project's (CMakeLists.txt), which every
// program prints for --version (gdl/command_line.hpp) and the Python module
// holds as aquasim.__version__.
#pragma once

namespace gdl {

// "MAJOR.MINOR.PATCH".
const char* version() noexcept;

}  // namespace gdl
