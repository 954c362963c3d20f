// The parsing driver: reads a source command by command and hands each one
// on, so a file is lowered while it is read and never held whole as an AST.
#pragma once

#include "ast.hpp"
#include "source.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gdl::detail {

// Calls `on_command` with each top-level command of `src`, in order. Throws
// ParseError at the first syntax error (and passes on what `on_command`
// throws). Releases the text behind the parser as it goes. Large files are
// read by parse_parallel, small ones by parse_sequential: both give the
// same commands, lines, columns and errors.
void parse_commands(SourceText& src, const std::function<void(ast::Command&)>& on_command);

// One reader, on the calling thread.
void parse_sequential(SourceText& src, const std::function<void(ast::Command&)>& on_command);

// Readers on threads of their own, each reading chunks of the text from a
// guessed command start; the calling thread lowers what they read, in file
// order, checking each guess against where the chunk before it ended (a
// wrong guess is read again there). Errors come in the order the file
// gives them: a syntax error is raised only after everything before it is
// lowered; an error in lowering stops the readers.
// False, having read nothing, when no reader thread could be started.
struct ParallelReading {
    unsigned readers = 2;
    std::size_t chunk_bytes = std::size_t(1) << 20;
};
bool parse_parallel(SourceText& src, const std::function<void(ast::Command&)>& on_command,
                    const ParallelReading& how);

// Makes the line and column a reader started at a command start gave a
// primitive (counted from 1, 1 there) the file's, given that start's own.
inline void place(ast::Command& cmd, std::uint32_t line, std::uint32_t column) {
    auto* prim = std::get_if<ast::Primitive>(&cmd);
    if (!prim || prim->line == 0) return;
    if (prim->line == 1) prim->column += column - 1;
    prim->line += line - 1;
}

// What a way of reading makes of a text, for the tests and the fuzzer that
// compare parse_sequential and parse_parallel: each command as text (which
// command, where, and for a primitive all the lowering reads of it) and
// the error ("line:column: message", or empty). With `fail_at_command`,
// lowering that command throws, as a lowering error would ("lowering failed").
struct ReadingSummary {
    std::vector<std::string> commands;
    std::string error;
};
using ReadingWay = std::function<void(SourceText&, const std::function<void(ast::Command&)>&)>;
ReadingSummary summarize_reading(const std::string& text, const ReadingWay& read,
                                 std::size_t fail_at_command = SIZE_MAX);

}  // namespace gdl::detail
