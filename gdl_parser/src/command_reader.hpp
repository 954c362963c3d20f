// Reads a source's commands one at a time, from its start or from any
// command start within it (the parallel reader starts one in each chunk).
#pragma once

#include "ast.hpp"
#include "grammar.hpp"
#include "source.hpp"

namespace gdl::detail {

class CommandReader {
public:
    // Reads from `from`. Lines and columns it gives its primitives count
    // from line 1, column 1 at `from`: a reader started within a file gives
    // lines relative to its start, and its user adds the start's own.
    CommandReader(const SourceText& src, const char* from);

    // Where the next command starts (after blanks and comments), or end.
    // Throws parser::SyntaxError at an unterminated comment.
    const char* skip();
    // The next command into `cmd`, with where it starts; false at the end.
    // Throws parser::SyntaxError; error() then makes its diagnostic.
    bool next(ast::Command& cmd, const char*& start);
    // Line and column of `p` (at or after the last command read), counted
    // as the primitives' are.
    std::pair<std::uint32_t, std::uint32_t> line_column(const char* p);

    // A reader that starts where `before` stopped takes the state the
    // hint of its first error may need (the primitive just before it).
    void follow(const CommandReader& before) {
        if (read_any_) return;
        have_primitive_ = before.have_primitive_;
        last_primitive_ = before.last_primitive_;
    }

    // The diagnostic for a SyntaxError that next() or skip() threw. It
    // reads line numbers, so the thread that owns the source's line cache
    // (the lowering's) must make it.
    ParseError error(const parser::SyntaxError& e) const;

private:
    const SourceText& src_;
    const parser::GrammarSource gs_;
    const char* p_;
    LineCursor lines_;  // the reader's own: src_'s belongs to the lowering's thread
    const char* no_command_at_ = nullptr;
    bool read_any_ = false;
    bool have_primitive_ = false;
    ast::Primitive last_primitive_;
};

}  // namespace gdl::detail
