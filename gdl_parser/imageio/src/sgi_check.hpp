// Structural checks of SGI image files before OpenSceneGraph decodes them:
// its reader trusts the header and the run-length tables, and a truncated or
// hostile file makes it write past its buffers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gdl {

// Empty if `file` (the whole file's bytes) is a well-formed SGI image that
// OSG can decode safely; otherwise a one-line reason.
std::string sgi_problem(const std::vector<std::uint8_t>& file);

}  // namespace gdl
