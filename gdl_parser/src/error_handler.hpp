// The grammar's one error handler and position annotation.
//
// Positions: rules tag their AST nodes with byte offsets (id_first/id_last of
// x3::position_tagged) instead of X3's position cache, whose vector of
// iterators would grow with every node of a multi-gigabyte input.
// Errors: an expectation failure anywhere in a command becomes a SyntaxError
// at the token that broke it, saying what was expected and what was found.
#pragma once

#include "config.hpp"
#include "source.hpp"

#include <type_traits>

namespace gdl::parser {

struct annotate_offsets {
    template <typename It, typename Attr, typename Ctx>
    void on_success(It const& first, It const& last, Attr& attr, Ctx const& ctx) const {
        if constexpr (std::is_base_of_v<x3::position_tagged, Attr>) {
            attr.id_first = int(offset_of(first, ctx));
            attr.id_last = int(offset_of(last, ctx));
        }
    }
};

struct report_expectation {
    template <typename It, typename Exception, typename Ctx>
    x3::error_handler_result on_error(It&, It const& last, Exception const& x, Ctx const&) const {
        const char* at = skipper_parser::skip(x.where(), last);
        throw SyntaxError{at,
                          "expected " + x.which() + ", found " + detail::describe_token(at, last)};
    }
};

}  // namespace gdl::parser
