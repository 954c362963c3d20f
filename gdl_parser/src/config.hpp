// Iterator, skipper and context types of the grammar, defined once
// (boost example x3/rexpr_full: config.hpp).
#pragma once

#include "tokens.hpp"

#include <boost/spirit/home/x3.hpp>

#include <functional>

namespace gdl::parser {

using iterator_type = const char*;
using skipper_type = skipper_parser;
using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<source_tag, const GrammarSource, phrase_context_type>;

}  // namespace gdl::parser
