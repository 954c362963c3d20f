#include "parse.hpp"

#include "command_reader.hpp"

#include <algorithm>
#include <sstream>
#include <type_traits>
#include <thread>

namespace gdl::detail {

namespace {

std::string command_summary(const ast::Command& cmd) {
    std::ostringstream o;
    o << cmd.index();
    std::visit(
        [&](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_base_of_v<ast::Tagged, T>) o << " @" << c.offset();
            if constexpr (std::is_same_v<T, ast::Primitive>) {
                o << " kind " << int(c.kind) << " n " << c.count.value << " at " << c.line << ':'
                  << c.column << " vn " << c.vertex_normals << " tc " << c.texcoords << " col "
                  << c.colors << (c.normal ? " normal" : "");
                for (double d : c.data) o << ' ' << d;
                for (auto s : c.swaps) o << " swap " << s;
            }
        },
        cmd);
    return o.str();
}

// What lowering the `fail_at_command`th command throws.
struct LoweringFailed {};

}  // namespace

ReadingSummary summarize_reading(const std::string& text, const ReadingWay& read,
                                 std::size_t fail_at_command) {
    SourceText src = SourceText::from_memory(text, "test.gdl");
    ReadingSummary out;
    try {
        read(src, [&](ast::Command& c) {
            if (out.commands.size() == fail_at_command) throw LoweringFailed{};
            out.commands.push_back(command_summary(c));
        });
    } catch (const ParseError& e) {
        out.error =
            std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.message();
    } catch (const LoweringFailed&) {
        out.error = "lowering failed";
    }
    return out;
}

void parse_sequential(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    CommandReader reader(src, src.begin());
    ast::Command cmd;
    const char* start = nullptr;
    try {
        while (reader.next(cmd, start)) {
            on_command(cmd);
            src.release_before(start);
        }
    } catch (const parser::SyntaxError& e) {
        throw reader.error(e);
    }
}

void parse_commands(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    // Below this size threads cost more than they save.
    constexpr std::size_t kParallelBytes = std::size_t(4) << 20;
    const unsigned cores = std::thread::hardware_concurrency();
    if (src.size() < kParallelBytes || cores < 2) return parse_sequential(src, on_command);
    // Lowering takes a third to a half of the time reading takes, so as
    // many readers as cores (the lowering thread mostly waits for them),
    // up to the point where lowering alone is what the file waits for.
    ParallelReading how;
    how.readers = std::min(cores, 4u);
    // A chunk's commands take about four times its text: chunks of a
    // sixty-fourth of the file, up to 1 MiB, keep a smaller file's memory
    // in proportion to it.
    how.chunk_bytes = std::clamp(src.size() / 64, std::size_t(64) << 10, std::size_t(1) << 20);
    if (!parse_parallel(src, on_command, how)) parse_sequential(src, on_command);
}

}  // namespace gdl::detail
