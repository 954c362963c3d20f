// A source file held for parsing: memory-mapped when it is a regular file, so
// the text costs page cache rather than heap, and pages behind the parser can
// be given back (`release_before`) — memory follows the model, not the text.
#pragma once

#include "gdl/diagnostics.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace gdl::detail {

// Line and column (1-based; columns count bytes) of byte offsets into a
// text, fast when the offsets come in increasing order. Not thread-safe:
// the parse thread keeps one of its own beside its SourceText's.
class LineCursor {
public:
    std::pair<std::uint32_t, std::uint32_t> at(const char* text, std::size_t size,
                                               std::size_t offset);
    // Tells the cursor what another cursor found at `offset`, so that the
    // next offsets after it need not be counted again.
    void seek(std::size_t offset, std::uint32_t line, std::uint32_t column);

private:
    std::size_t offset_ = 0;
    std::uint32_t line_ = 1;
    std::size_t line_start_ = 0;
};

class SourceText {
public:
    // Opens and maps `path`. Throws gdl::Error with the reason on failure
    // (missing, a directory, unreadable, larger than `max_bytes`).
    static SourceText open(const std::string& path, std::size_t max_bytes);
    static SourceText from_memory(std::string_view text, std::string name);

    SourceText(SourceText&&) noexcept;
    SourceText& operator=(SourceText&&) = delete;
    SourceText(const SourceText&) = delete;
    ~SourceText();

    const char* begin() const { return data_; }
    const char* end() const { return data_ + size_; }
    std::size_t size() const { return size_; }
    const std::string& name() const { return name_; }
    std::uint32_t file_index = 0;  // in Scene::files

    // Tells the kernel the text before `p` will not be read again soon.
    void release_before(const char* p);

    // Line and column (1-based) of a byte offset. Fast when offsets come in
    // increasing order, as the parser's do.
    std::pair<std::uint32_t, std::uint32_t> line_column(std::size_t offset) const {
        return cursor_.at(data_, size_, offset);
    }
    // What a LineCursor of another thread found at `offset`.
    void seek_line(std::size_t offset, std::uint32_t line, std::uint32_t column) const {
        cursor_.seek(offset, line, column);
    }
    // The text of the line holding `offset` (or a window of a very long one)
    // and the 1-based position of `offset` within it.
    std::pair<std::string, std::uint32_t> line_excerpt(std::size_t offset) const;
    Diagnostic diagnostic(Severity, std::size_t offset, std::string message) const;

private:
    SourceText() = default;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t mapped_ = 0;  // bytes mapped; 0 when held in `owned_`
    std::size_t released_ = 0;
    std::string owned_;
    std::string name_;
    mutable LineCursor cursor_;  // line_column's memo
};

// A syntax or semantic problem at a byte offset of the source being parsed;
// the driver turns it into a ParseError with line, column and source line.
struct SourceError {
    std::size_t offset;
    std::string message;
};

// How a token at `p` reads in a message: 'word', a number, or "end of file".
std::string describe_token(const char* p, const char* end);

// Piece k's guessed start when a text is read in pieces of `size` bytes on
// several threads: in [k * size, (k + 1) * size] of the text, the first word
// of the first line there that starts (after blanks) with a command
// `starts(p, end)` accepts, else the stretch's end. Increasing in k, and a
// stretch is scanned once at most, so guessing is linear in the text.
template <class Starts>
const char* guess_piece_start(const char* begin, const char* end, std::size_t size, std::size_t k,
                              Starts&& starts) {
    if (k == 0) return begin;
    if (std::size_t(end - begin) / size < k) return end;
    const char* p = begin + k * size;
    const char* limit = std::size_t(end - p) > size ? p + size : end;
    while (p < limit) {
        const auto* nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(limit - p)));
        if (!nl) break;
        const char* q = nl + 1;
        while (q < end && (*q == ' ' || *q == '\t')) ++q;
        if (starts(q, end)) return q;
        p = nl + 1;
    }
    return limit;
}

}  // namespace gdl::detail
