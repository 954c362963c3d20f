// Custom X3 parsers for the commands whose layout X3 cannot state
// declaratively: a primitive's vertex layout depends on its header (count and
// layout words), and `rotate` takes its two arguments in either order.
#pragma once

#include "ast.hpp"
#include "tokens.hpp"

namespace gdl::parser {

struct primitive_parser : x3::parser<primitive_parser> {
    using attribute_type = ast::Primitive;
    static bool const has_attribute = true;

    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& prim) const {
        const char* p = skipper_parser::skip(first, last);
        if (!read_kind(p, last, prim.kind)) return false;
        read_body(p, last, x3::get<source_tag>(ctx), prim);
        first = p;
        return true;
    }
    static bool read_kind(const char*& p, const char* end, ast::PrimitiveKind& kind);
    // Reads count, layout words and vertices; throws SyntaxError on any fault.
    static void read_body(const char*& p, const char* end, const GrammarSource& src,
                          ast::Primitive& prim);
};

struct rotate_args_parser : x3::parser<rotate_args_parser> {
    using attribute_type = ast::Rotate;
    static bool const has_attribute = true;
    template <typename It, typename Ctx, typename RCtx, typename Attr>
    bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& r) const {
        return read(first, last, r);
    }
    // `ANGLE AXIS` or `AXIS ANGLE`.
    static bool read(const char*& p, const char* end, ast::Rotate& r);
};

}  // namespace gdl::parser

namespace boost::spirit::x3 {
template <>
struct get_info<gdl::parser::rotate_args_parser> {
    using result_type = std::string;
    std::string operator()(gdl::parser::rotate_args_parser const&) const {
        return "an angle and an axis (x, y or z)";
    }
};
}  // namespace boost::spirit::x3
