// The parsing driver: reads a source command by command and hands each one
// on, so a file is lowered while it is read and never held whole as an AST.
#pragma once

#include "ast.hpp"
#include "source.hpp"

#include <functional>

namespace gdl::detail {

// Calls `on_command` with each top-level command of `src`, in order. Throws
// ParseError at the first syntax error (and passes on what `on_command`
// throws). Releases the text behind the parser as it goes.
void parse_commands(SourceText& src, const std::function<void(ast::Command&)>& on_command);

}  // namespace gdl::detail
