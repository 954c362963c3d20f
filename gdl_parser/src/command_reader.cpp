#include "command_reader.hpp"

#include "primitive_parser.hpp"

#include <string_view>
#include <tuple>

namespace gdl::detail {

namespace {

namespace x3 = boost::spirit::x3;

// What to say when no command starts at `at`.
std::string no_command_message(const char* at, const char* end, const SourceText& src,
                               const ast::Primitive* last_primitive) {
    if (at == src.begin() && end - at >= 3 && std::string_view(at, 3) == "\xEF\xBB\xBF")
        return "the file starts with a UTF-8 byte order mark (bytes EF BB BF); NPSGDL2 is "
               "plain ASCII text: remove the mark";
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
            msg += "; the " + std::string(ast::kind_word(last_primitive->kind)) + " at line " +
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

CommandReader::CommandReader(const SourceText& src, const char* from)
    : src_(src), gs_{src.begin(), src.end()}, p_(from) {
    lines_.seek(std::size_t(from - src.begin()), 1, 1);
}

const char* CommandReader::skip() {
    p_ = parser::skipper_parser::skip(p_, src_.end());
    return p_;
}

bool CommandReader::next(ast::Command& cmd, const char*& start) {
    auto const grammar = x3::with<parser::source_tag>(gs_)[parser::command_rule()];
    const char* const end = src_.end();
    skip();
    if (p_ == end) return false;
    start = p_;
    // Primitives are nearly all of a large model's commands: read in place
    // by the parser X3 would call for them (the first of its alternatives),
    // without the temporary attribute X3 reads into and then moves into the
    // variant, a few hundred bytes each. Positions as X3's on_success sets.
    const char* q = p_;
    ast::PrimitiveKind kind;
    if (parser::primitive_parser::read_kind(q, end, kind)) {
        auto* prim = std::get_if<ast::Primitive>(&cmd);
        if (prim)
            *prim = ast::Primitive();
        else
            prim = &cmd.emplace<ast::Primitive>();
        prim->kind = kind;
        parser::primitive_parser::read_body(q, end, gs_, *prim);
        prim->id_first = int(start - src_.begin());
        prim->id_last = int(q - src_.begin());
        p_ = q;
    } else if (!x3::phrase_parse(p_, end, grammar, parser::skipper_parser{}, cmd,
                                 x3::skip_flag::dont_post_skip)) {
        no_command_at_ = start;
        throw parser::SyntaxError{start, {}};
    }
    read_any_ = true;
    if (auto* prim = std::get_if<ast::Primitive>(&cmd)) {
        std::tie(prim->line, prim->column) = line_column(start);
        have_primitive_ = true;
        last_primitive_.kind = prim->kind;
        last_primitive_.count = prim->count;
        last_primitive_.id_first = prim->id_first;
    } else {
        have_primitive_ = false;
    }
    return true;
}

std::pair<std::uint32_t, std::uint32_t> CommandReader::line_column(const char* p) {
    return lines_.at(src_.begin(), src_.size(), std::size_t(p - src_.begin()));
}

ParseError CommandReader::error(const parser::SyntaxError& e) const {
    std::string message = e.message;
    if (e.message.empty() && e.at == no_command_at_)
        message = no_command_message(e.at, src_.end(), src_,
                                     have_primitive_ ? &last_primitive_ : nullptr);
    return ParseError(src_.diagnostic(Severity::Error, std::size_t(e.at - src_.begin()), message));
}

}  // namespace gdl::detail
