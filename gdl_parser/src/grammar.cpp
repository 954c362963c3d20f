#include "grammar_def.hpp"

namespace gdl::parser {
BOOST_SPIRIT_INSTANTIATE(command_type, iterator_type, context_type)
command_type const& command_rule() { return command; }
}  // namespace gdl::parser
