#include "parse.hpp"

#include "grammar.hpp"

namespace gdl::detail {

namespace {

const char* kind_name(ast::PrimitiveKind k) {
    switch (k) {
    case ast::PrimitiveKind::Polygon: return "polygon";
    case ast::PrimitiveKind::TMesh: return "tmesh";
    case ast::PrimitiveKind::QStrip: return "qstrip";
    case ast::PrimitiveKind::Line: return "line";
    case ast::PrimitiveKind::ClosedLine: return "closedline";
    }
    return "primitive";
}

// What to say when no command starts at `at`.
std::string no_command_message(const char* at, const char* end, const SourceText& src,
                               const ast::Primitive* last_primitive) {
    const char* q = at;
    double ignored;
    bool is_number = false;
    try {
        is_number = parser::number_parser::read(q, end, ignored);
    } catch (const parser::SyntaxError&) {
        is_number = true;
    }
    std::string token = describe_token(at, end);
    if (is_number) {
        std::string msg = "expected a command, found the number " + token;
        if (last_primitive) {
            auto [line, col] = src.line_column(last_primitive->offset());
            (void)col;
            msg += "; the " + std::string(kind_name(last_primitive->kind)) + " at line " +
                   std::to_string(line) + " has more numbers than its count of " +
                   std::to_string(last_primitive->count.value) + " vertices";
        }
        return msg;
    }
    const char* w = at;
    if (parser::name_parser::read(w, end)) return "unknown command " + token;
    return "expected a command, found " + token;
}

}  // namespace

void parse_commands(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    namespace x3 = boost::spirit::x3;
    const parser::GrammarSource gs{src.begin(), src.end()};
    auto const grammar = x3::with<parser::source_tag>(gs)[parser::command_rule()];
    const char* p = src.begin();
    const char* const end = src.end();
    ast::Command cmd;
    // The last primitive's header, for the hint when numbers overflow it.
    bool have_primitive = false;
    ast::Primitive last_primitive;
    try {
        for (;;) {
            p = parser::skipper_parser::skip(p, end);
            if (p == end) break;
            const char* start = p;
            if (!x3::phrase_parse(p, end, grammar, parser::skipper_parser{}, cmd,
                                  x3::skip_flag::dont_post_skip)) {
                throw parser::SyntaxError{
                    start, no_command_message(start, end, src,
                                              have_primitive ? &last_primitive : nullptr)};
            }
            if (auto* prim = std::get_if<ast::Primitive>(&cmd)) {
                have_primitive = true;
                last_primitive.kind = prim->kind;
                last_primitive.count = prim->count;
                last_primitive.id_first = prim->id_first;
            } else {
                have_primitive = false;
            }
            on_command(cmd);
            src.release_before(start);
        }
    } catch (const parser::SyntaxError& e) {
        throw ParseError(src.diagnostic(Severity::Error, std::size_t(e.at - src.begin()),
                                        e.message));
    }
}

}  // namespace gdl::detail
