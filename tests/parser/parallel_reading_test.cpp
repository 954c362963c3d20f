// Large files are read by several readers at once, each from a guessed
// command start in its chunk of the text (gdl_parser/src/parse_parallel.cpp).
// Whatever the guesses hit (block comments holding polygon lines, a tmesh's
// swaps, definitions spread over lines, errors), the commands, their lines
// and columns, and the first error must be exactly what one reader gives.
// Tiny chunks put a guess every few bytes, so every case is met often.
#include <catch2/catch.hpp>

#include "gdl/diagnostics.hpp"
#include "parse.hpp"

#include <iterator>
#include <random>
#include <string>
#include <vector>

using namespace gdl::detail;
namespace ast = gdl::ast;

namespace {

// Reads `text` with `parse_parallel` as `how` says.
ReadingWay parallel(const ParallelReading& how) {
    return [how](SourceText& s, const auto& f) { parse_parallel(s, f, how); };
}

// A model text of the kinds of lines that fool a guessed start.
std::string random_model(std::mt19937& rng, int pieces, bool with_error) {
    auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    auto num = [&] { return std::to_string(pick(2000) - 1000) + "." + std::to_string(pick(100)); };
    std::string t;
    const int error_at = with_error ? pick(pieces) : -1;
    for (int i = 0; i < pieces; ++i) {
        if (i == error_at) {
            const char* errors[] = {"polygon 3 0 0 0 1 0 0 0 1 0 7\n", "bogus 1 2\n",
                                    "polygon 3\n 0 0 0\n 1 0 0\n", "setcolor 1 nan 0\n",
                                    "/* never closed\npolygon 3\n"};
            t += errors[pick(5)];
            if (pick(2)) break;  // an unterminated comment or a short polygon at the end
            continue;
        }
        const std::string indent(std::size_t(pick(3)), ' ');
        switch (pick(8)) {
        case 0:
        case 1:
        case 2: {  // a polygon, maybe with normals, its layout word maybe on the next line
            const int n = 3 + pick(3);
            const bool normals = pick(2);
            t += indent + "polygon " + std::to_string(n);
            if (normals) t += pick(2) ? " vertexnormals" : "\n  vertexnormals";
            t += "\n";
            for (int v = 0; v < n; ++v) {
                t += indent + "  " + num() + " " + num() + " " + num();
                if (normals) t += " 0 1 0";
                t += pick(4) ? "\n" : " ";
            }
            t += "\n";
            break;
        }
        case 3: {  // a tmesh with swaps on lines of their own
            const int n = 3 + pick(6);
            t += "tmesh " + std::to_string(n) + "\n";
            for (int v = 0; v < n; ++v) {
                if (v > 1 && pick(3) == 0) t += "swap\n";
                t += num() + " 0 " + num() + "\n";
            }
            break;
        }
        case 4:  // a block comment holding what looks like commands
            t += "/* an old version:\npolygon 3\n  1 2 3\nline 2 0 0 0\n*/\n";
            break;
        case 5: t += "// polygon 3 in a line comment\nline 2 0 0 0 1 1 1\n"; break;
        case 6:  // a definition over several lines
            t += "defmaterial m" + std::to_string(i) +
                 "\n  diffuse 1 0 0\n  specular 0 0 0\ndefend\n";
            break;
        default: t += indent + "closedline 3 0 0 0 1 0 0 0 1 0   /* inline */ setcolor 1 1 1\n";
        }
    }
    return t;
}

}  // namespace

TEST_CASE("readers in parallel give what one reader gives, whatever the chunk starts hit",
          "[parse][parallel]") {
    std::mt19937 rng(20261215);
    // Each chunk is a hand-over between threads: under the sanitizers a
    // text in chunks of a byte takes a while, so each round reads every
    // chunking once, with 1, 2 or 3 readers in turn.
    for (int round = 0; round < 40; ++round) {
        const bool with_error = round % 3 == 0;
        const std::string text = random_model(rng, 20 + round % 30, with_error);
        const ReadingSummary one = summarize_reading(text, parse_sequential);
        if (!with_error) REQUIRE(one.error.empty());
        const std::size_t chunks[] = {1 + std::size_t(round % 4), 7, 61, 400, text.size()};
        for (std::size_t i = 0; i < std::size(chunks); ++i) {
            const std::size_t chunk = chunks[i];
            const unsigned readers = 1 + unsigned(round + int(i)) % 3;
            {
                INFO("round " << round << ", chunks of " << chunk << " bytes, " << readers
                              << " readers\n"
                              << text);
                ParallelReading how;
                how.readers = readers;
                how.chunk_bytes = chunk;
                const ReadingSummary many = summarize_reading(text, parallel(how));
                REQUIRE(many.error == one.error);
                REQUIRE(many.commands == one.commands);
            }
        }
    }
}

TEST_CASE("an error in lowering stops the parallel readers, before a later syntax error",
          "[parse][parallel]") {
    std::mt19937 rng(7);
    std::string text = random_model(rng, 200, false);
    text += "bogus\n";
    const ReadingSummary one = summarize_reading(text, parse_sequential, 50);
    REQUIRE(one.error == "lowering failed");
    ParallelReading how;
    how.chunk_bytes = 64;
    const ReadingSummary many = summarize_reading(text, parallel(how), 50);
    CHECK(many.error == "lowering failed");
    CHECK(many.commands == one.commands);
}

TEST_CASE("an empty text and a text of comments read in parallel as nothing", "[parse][parallel]") {
    ParallelReading how;
    how.chunk_bytes = 3;
    for (std::string text : {"", "\n\n", "/* polygon 3\n0 0 0 */\n// polygon\n", "   "}) {
        const ReadingSummary many = summarize_reading(text, parallel(how));
        CHECK(many.commands.empty());
        CHECK(many.error.empty());
    }
    CHECK(summarize_reading("/* polygon 3\n", parallel(how)).error ==
          summarize_reading("/* polygon 3\n", parse_sequential).error);
}
