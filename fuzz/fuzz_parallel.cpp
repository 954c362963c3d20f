// libFuzzer target: the parallel reader against the sequential one.
//
// Large files are read by several threads, each from a guessed command
// start in its chunk (gdl_parser/src/parse_parallel.cpp). Here any text is
// read both ways, the parallel one with chunks of 1 to 64 bytes (from the
// input's first byte) so that a guess falls every few bytes: in comments,
// numbers, words, errors. The contract: the same commands, with the same
// lines and columns, and the same first error, message and position.
#include "parse.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    gdl::detail::ParallelReading how;
    how.chunk_bytes = 1 + data[0] % 64;
    how.readers = 1 + data[0] / 64 % 3;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    using gdl::detail::summarize_reading;
    const auto one = summarize_reading(text, gdl::detail::parse_sequential);
    const auto many = summarize_reading(text, [&](gdl::detail::SourceText& s, const auto& f) {
        gdl::detail::parse_parallel(s, f, how);
    });
    if (many.error != one.error || many.commands != one.commands) std::abort();
    return 0;
}
