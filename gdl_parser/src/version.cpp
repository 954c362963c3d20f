#include "gdl/version.hpp"

#ifndef GDL_VERSION
#error "GDL_VERSION: the project's version (gdl_parser/CMakeLists.txt)"
#endif

namespace gdl {

const char* version() noexcept { return GDL_VERSION; }

}  // namespace gdl
