#include "parse.hpp"

#include "grammar.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>
#include <tuple>

namespace gdl::detail {

namespace {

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

namespace {

namespace x3 = boost::spirit::x3;

// Reads commands one at a time; the state a syntax error's hint needs (the
// last primitive's header) is kept between them.
class CommandReader {
public:
    explicit CommandReader(const SourceText& src)
        : src_(src), gs_{src.begin(), src.end()}, p_(src.begin()) {}

    // The next command into `cmd`, with where it starts; false at the end.
    // Throws parser::SyntaxError; `pending_hint()` then says whether the
    // message still needs no_command_message (which reads line numbers, so
    // the thread that owns the source's line cache must make it).
    bool next(ast::Command& cmd, const char*& start) {
        auto const grammar = x3::with<parser::source_tag>(gs_)[parser::command_rule()];
        const char* const end = src_.end();
        p_ = parser::skipper_parser::skip(p_, end);
        if (p_ == end) return false;
        start = p_;
        if (!x3::phrase_parse(p_, end, grammar, parser::skipper_parser{}, cmd,
                              x3::skip_flag::dont_post_skip)) {
            no_command_at_ = start;
            throw parser::SyntaxError{start, {}};
        }
        if (auto* prim = std::get_if<ast::Primitive>(&cmd)) {
            std::tie(prim->line, prim->column) =
                lines_.at(src_.begin(), src_.size(), std::size_t(start - src_.begin()));
            have_primitive_ = true;
            last_primitive_.kind = prim->kind;
            last_primitive_.count = prim->count;
            last_primitive_.id_first = prim->id_first;
        } else {
            have_primitive_ = false;
        }
        return true;
    }

    // The diagnostic for a SyntaxError that next() threw.
    ParseError error(const parser::SyntaxError& e) const {
        std::string message = e.message;
        if (e.message.empty() && e.at == no_command_at_)
            message = no_command_message(e.at, src_.end(), src_,
                                         have_primitive_ ? &last_primitive_ : nullptr);
        return ParseError(
            src_.diagnostic(Severity::Error, std::size_t(e.at - src_.begin()), message));
    }

private:
    const SourceText& src_;
    const parser::GrammarSource gs_;
    const char* p_;
    LineCursor lines_;  // the reader's own: src_'s belongs to the lowering's thread
    const char* no_command_at_ = nullptr;
    bool have_primitive_ = false;
    ast::Primitive last_primitive_;
};

void parse_sequential(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    CommandReader reader(src);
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

// Large files: one thread reads commands (the grammar, the numbers) while the
// calling thread lowers them, in batches through a bounded queue. Commands
// reach `on_command` in file order and errors come in the order the file
// gives them: a syntax error is raised only after everything before it is
// lowered; an error in lowering stops the reader.
void parse_pipelined(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    struct Batch {
        std::vector<ast::Command> commands;
        const char* last_start = nullptr;
    };
    // A batch ends after kBatch commands or kBatchBytes of text, whichever
    // comes first (a tmesh strip of thousands of vertices is one command).
    constexpr std::size_t kBatch = 1024, kBatchBytes = std::size_t(256) << 10, kQueued = 8;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Batch> queue;
    // Lowered batches go back to the reader, which reads the next ones into
    // them. Freed and allocated anew, a batch's third of a megabyte would go
    // back to the system now and then (glibc trims its thread arenas) and
    // come back as fresh pages for the kernel to zero: on a 2M-triangle file
    // that was a hundred megabytes of page faults. What a command holds on
    // the heap (a long polygon's vertices, names) is freed in the reader's
    // thread, which allocated it: glibc frees fastest there.
    std::vector<Batch> returned;
    bool finished = false, cancelled = false;
    std::optional<parser::SyntaxError> syntax_error;
    std::exception_ptr failure;
    CommandReader reader(src);

    std::thread producer([&] {
        Batch batch;
        std::vector<Batch> spare;  // lowered batches, emptied, to read into again
        auto hand_over = [&]() {
            {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return queue.size() < kQueued || cancelled; });
                if (cancelled) return false;
                queue.push_back(std::move(batch));
                for (Batch& b : returned) spare.push_back(std::move(b));
                returned.clear();
                changed.notify_all();
            }
            if (spare.empty()) {
                batch = Batch{};
                batch.commands.reserve(kBatch);
            } else {
                batch = std::move(spare.back());
                spare.pop_back();
                batch.commands.clear();  // keeps the capacity
                batch.last_start = nullptr;
            }
            return true;
        };
        bool reading = false;  // the batch's last command is being read
        try {
            batch.commands.reserve(kBatch);
            const char* start = nullptr;
            const char* batch_start = nullptr;
            for (;;) {
                // Read straight into the batch: a command is a few hundred
                // bytes, and millions of them are read. A command the reader
                // fails on is taken out again (below, and in the handlers).
                batch.commands.emplace_back();
                reading = true;
                if (!reader.next(batch.commands.back(), start)) break;
                reading = false;
                if (batch.commands.size() == 1) batch_start = start;
                batch.last_start = start;
                if ((batch.commands.size() == kBatch ||
                     std::size_t(start - batch_start) >= kBatchBytes) &&
                    !hand_over())
                    return;
            }
        } catch (const parser::SyntaxError& e) {
            std::lock_guard<std::mutex> lock(mutex);
            syntax_error = e;
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            failure = std::current_exception();
        }
        if (reading) batch.commands.pop_back();
        if (!batch.commands.empty()) hand_over();
        std::lock_guard<std::mutex> lock(mutex);
        finished = true;
        changed.notify_all();
    });
    struct Join {  // however the consumer leaves, the reader stops first
        std::thread& t;
        std::mutex& m;
        std::condition_variable& c;
        bool& cancelled;
        ~Join() {
            {
                std::lock_guard<std::mutex> lock(m);
                cancelled = true;
            }
            c.notify_all();
            t.join();
        }
    } join{producer, mutex, changed, cancelled};

    for (;;) {
        Batch batch;
        {
            std::unique_lock<std::mutex> lock(mutex);
            changed.wait(lock, [&] { return !queue.empty() || finished; });
            if (queue.empty()) break;
            batch = std::move(queue.front());
            queue.pop_front();
            changed.notify_all();
        }
        for (ast::Command& c : batch.commands) on_command(c);
        src.release_before(batch.last_start);
        std::lock_guard<std::mutex> lock(mutex);
        returned.push_back(std::move(batch));
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (failure) std::rethrow_exception(failure);
    if (syntax_error) throw reader.error(*syntax_error);
}

}  // namespace

void parse_commands(SourceText& src, const std::function<void(ast::Command&)>& on_command) {
    // Below this size a thread costs more than it saves.
    constexpr std::size_t kPipelineBytes = std::size_t(4) << 20;
    if (src.size() >= kPipelineBytes && std::thread::hardware_concurrency() > 1)
        parse_pipelined(src, on_command);
    else
        parse_sequential(src, on_command);
}

}  // namespace gdl::detail
