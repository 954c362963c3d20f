// The canonical NPSGDL2 printer, behind `gdlfmt`.
//
// Canonical form: lower-case keywords, one command per line, definition
// blocks with their properties indented, one vertex per line, `swap` on its
// own line, indentation following the matrix stack, numbers in their
// shortest exact form (so parse -> print -> parse gives the same model),
// file names quoted. Comments are kept: those between commands where they
// stand, those inside a command just before it. Blank lines between commands
// are kept (at most one).
#pragma once

#include <string>
#include <string_view>

namespace gdl {

// Formats `text` (named `name` in diagnostics). Throws ParseError on a syntax
// error; only syntax is checked (names, ranges and files are not resolved).
std::string format_gdl(std::string_view text, const std::string& name);

// The same for a file on disk.
std::string format_gdl_file(const std::string& path);

// Compares two scenes as models: geometry, primitives, states, materials,
// textures, lights and node structure; source positions and file names are
// not compared. Returns an empty string when equal, else the first difference.
std::string compare_scenes(const struct Scene& a, const struct Scene& b);

}  // namespace gdl
