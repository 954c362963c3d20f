// The NPSGDL2 grammar's public face: one rule, `command`, parsing a single
// top-level command into ast::Command. The driver (parse.cpp) calls it in a
// loop so that a file is lowered as it is read, never held whole as an AST.
#pragma once

#include "ast.hpp"
#include "config.hpp"

#include <boost/spirit/home/x3.hpp>

namespace gdl::parser {

struct command_class;
using command_type = x3::rule<command_class, ast::Command>;
BOOST_SPIRIT_DECLARE(command_type)
command_type const& command_rule();

}  // namespace gdl::parser
