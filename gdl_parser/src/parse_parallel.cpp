// parse_parallel: readers on their own threads read the text in chunks,
// each from a guessed command start; the calling thread lowers their
// commands in file order. A chunk's guess holds when the chunk before it,
// read from a start that held, stops exactly there: then both readers saw
// the commands a single reader would have. A guess that does not hold (a
// line inside a block comment that looks like a polygon, a start in the
// middle of a long tmesh) is dropped, and the calling thread reads on from
// where the last good chunk stopped to the next chunk's start itself.
#include "parse.hpp"

#include "command_reader.hpp"
#include "primitive_parser.hpp"

#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <tuple>
#include <type_traits>
#include <variant>

namespace gdl::detail {

namespace {

// A batch ends after kBatch commands or kBatchBytes of text, whichever
// comes first (a tmesh strip of thousands of vertices is one command).
constexpr std::size_t kBatch = 1024, kBatchBytes = std::size_t(256) << 10;

struct Batch {
    std::vector<ast::Command> commands;
    const char* last_start = nullptr;
    unsigned reader = 0;  // that filled it
};

struct Chunk {
    // Set by the reader that claims it. `start` is a guess: the first
    // line of the chunk's stretch that begins with a primitive's word.
    bool known = false;
    const char* start = nullptr;
    const char* stop = nullptr;  // the next chunk's start
    std::unique_ptr<CommandReader> reader;
    std::deque<Batch> batches;  // read, not yet lowered
    bool discarded = false;     // its guess did not hold: read no further
    bool done = false;
    // Where reading stopped: the first command start at or after `stop`
    // (or the end), with its line and column counted from `start`.
    const char* landing = nullptr;
    std::uint32_t landing_line = 1, landing_column = 1;
    std::optional<parser::SyntaxError> syntax_error;
    std::exception_ptr failure;
};

bool starts_primitive(const char* p, const char* end) {
    ast::PrimitiveKind ignored;
    return parser::primitive_parser::read_kind(p, end, ignored);
}

// Chunk k's guessed start: at a line that starts with a primitive's word.
const char* guess_start(const char* begin, const char* end, std::size_t size, std::size_t k) {
    return guess_piece_start(begin, end, size, k, starts_primitive);
}

class ParallelParse {
public:
    ParallelParse(SourceText& src, const std::function<void(ast::Command&)>& on_command,
                  const ParallelReading& how)
        : src_(src),
          on_command_(on_command),
          size_(std::max<std::size_t>(how.chunk_bytes, 1)),
          chunks_count_(src.size() / size_ + 1),
          ahead_(std::max(how.readers, 1u) + 1) {
        chunks_.resize(chunks_count_);
        returned_.resize(std::max(how.readers, 1u));
        for (unsigned r = 0; r < returned_.size(); ++r) {
            try {
                readers_.emplace_back([this, r] { read(r); });
            } catch (const std::system_error&) {
                // No more threads to be had (a limit on processes or memory):
                // read with those that started; with none, the caller reads.
                if (readers_.empty()) throw;
                break;
            }
        }
    }
    ~ParallelParse() {  // however lowering ends, the readers stop first
        {
            std::lock_guard<std::mutex> lock(mutex_);
            cancelled_ = true;
        }
        changed_.notify_all();
        for (std::thread& t : readers_) t.join();
    }

    void lower() {
        const char* const end = src_.end();
        std::size_t k = 0;  // the next chunk to look at
        for (;;) {
            if (pos_ == end) return;
            Chunk* c = k < chunks_count_ ? &known_chunk(k) : nullptr;
            if (c && c->start < pos_) {
                discard(*c);
                advance(++k);
            } else if (!c || c->start > pos_) {
                read_on_to(c ? c->start : end);
            } else {
                lower_chunk(*c);
                advance(++k);
            }
        }
    }

private:
    // --- the readers' side ---

    void read(unsigned self) {
        std::vector<Batch> spare;  // lowered batches, to read into again
        for (;;) {
            std::size_t k;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                changed_.wait(lock, [&] {
                    return cancelled_ || claimed_ == chunks_count_ || claimed_ < lowered_ + ahead_;
                });
                if (cancelled_ || claimed_ == chunks_count_) return;
                k = claimed_++;
            }
            Chunk& c = chunks_[k];
            const char* start = guess_start(src_.begin(), src_.end(), size_, k);
            const char* stop = guess_start(src_.begin(), src_.end(), size_, k + 1);
            {
                std::lock_guard<std::mutex> lock(mutex_);
                c.start = start;
                c.stop = stop;
                c.reader = std::make_unique<CommandReader>(src_, start);
                c.known = true;
            }
            changed_.notify_all();
            read_chunk(c, self, spare);
        }
    }

    void read_chunk(Chunk& c, unsigned self, std::vector<Batch>& spare) {
        CommandReader& reader = *c.reader;
        const char* const end = src_.end();
        Batch batch = take_spare(spare, self);
        // Hands the batch over; false when the chunk is no longer wanted.
        auto hand_over = [&] {
            std::lock_guard<std::mutex> lock(mutex_);
            if (cancelled_ || c.discarded) return false;
            c.batches.push_back(std::move(batch));
            for (Batch& b : returned_[self]) spare.push_back(std::move(b));
            returned_[self].clear();
            changed_.notify_all();
            return true;
        };
        bool reading = false;  // the batch's last command is being read
        const char* landing = nullptr;
        try {
            const char* batch_start = nullptr;
            for (;;) {
                const char* next = reader.skip();
                if (next == end || next >= c.stop) {
                    landing = next;
                    break;
                }
                // Read straight into the batch: a command is a few hundred
                // bytes, and millions of them are read. In place as a
                // Primitive: emplace_back() would value-initialize the
                // variant, whose default constructor is not user-provided,
                // and so zero all 320 bytes before constructing it.
                static_assert(
                    std::is_same_v<std::variant_alternative_t<0, ast::Command>, ast::Primitive>);
                batch.commands.emplace_back(std::in_place_index<0>);
                reading = true;
                const char* start = nullptr;
                reader.next(batch.commands.back(), start);
                reading = false;
                if (batch.commands.size() == 1) batch_start = start;
                batch.last_start = start;
                if (batch.commands.size() == kBatch ||
                    std::size_t(start - batch_start) >= kBatchBytes) {
                    if (!hand_over()) return finish(c, nullptr);
                    batch = take_spare(spare, self);
                }
            }
        } catch (const parser::SyntaxError& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            c.syntax_error = e;
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            c.failure = std::current_exception();
        }
        if (reading) batch.commands.pop_back();
        if (!batch.commands.empty() && !hand_over()) spare.push_back(std::move(batch));
        finish(c, landing);
    }

    void finish(Chunk& c, const char* landing) {
        std::pair<std::uint32_t, std::uint32_t> at{1, 1};
        if (landing) at = c.reader->line_column(landing);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            c.landing = landing;
            std::tie(c.landing_line, c.landing_column) = at;
            c.done = true;
        }
        changed_.notify_all();
    }

    // Lowered batches come back to the reader that filled them, which reads
    // the next ones into them. Freed and allocated anew, their third of a
    // megabyte would go back to the system now and then (glibc trims its
    // thread arenas) and come back as fresh pages for the kernel to zero.
    // What a command holds on the heap (a long polygon's vertices, names) is
    // freed in the thread that allocated it, where glibc frees fastest.
    static Batch take_spare(std::vector<Batch>& spare, unsigned self) {
        Batch b;
        if (spare.empty()) {
            b.commands.reserve(kBatch);
        } else {
            b = std::move(spare.back());
            spare.pop_back();
            b.commands.clear();  // keeps the capacity
            b.last_start = nullptr;
        }
        b.reader = self;
        return b;
    }

    // --- the lowering side ---

    Chunk& known_chunk(std::size_t k) {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return chunks_[k].known; });
        return chunks_[k];
    }

    void advance(std::size_t k) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            lowered_ = k;
        }
        changed_.notify_all();
    }

    void give_back(Batch&& b) {
        std::lock_guard<std::mutex> lock(mutex_);
        returned_[b.reader].push_back(std::move(b));
    }

    void discard(Chunk& c) {
        std::deque<Batch> batches;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            c.discarded = true;
            batches.swap(c.batches);
        }
        for (Batch& b : batches) give_back(std::move(b));
    }

    void lower_chunk(Chunk& c) {
        for (;;) {
            Batch batch;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                changed_.wait(lock, [&] { return !c.batches.empty() || c.done; });
                if (c.batches.empty()) break;
                batch = std::move(c.batches.front());
                c.batches.pop_front();
            }
            for (ast::Command& cmd : batch.commands) {
                place(cmd, line_, column_);
                on_command_(cmd);
            }
            src_.release_before(batch.last_start);
            give_back(std::move(batch));
        }
        // Read whole: the reader is this thread's now. One that read no
        // command before its error takes the hint's state from the one before.
        if (previous_) c.reader->follow(*previous_);
        if (c.failure) std::rethrow_exception(c.failure);
        if (c.syntax_error) throw c.reader->error(*c.syntax_error);
        moved_to(c.landing, c.landing_line, c.landing_column, c.reader.get());
    }

    // Reads and lowers on this thread from pos_ to the first command start
    // at or after `stop`: where no chunk's guess holds.
    void read_on_to(const char* stop) {
        auto reader = std::make_unique<CommandReader>(src_, pos_);
        if (previous_) reader->follow(*previous_);
        own_ = std::move(reader);
        previous_ = own_.get();
        const char* const end = src_.end();
        try {
            for (;;) {
                const char* next = own_->skip();
                if (next == end || next >= stop) {
                    auto [line, column] = own_->line_column(next);
                    return moved_to(next, line, column, own_.get());
                }
                ast::Command cmd;
                const char* start = nullptr;
                own_->next(cmd, start);
                place(cmd, line_, column_);
                on_command_(cmd);
                src_.release_before(start);
            }
        } catch (const parser::SyntaxError& e) {
            throw own_->error(e);
        }
    }

    // Lowering has reached `at`, at (line, column) counted from pos_.
    void moved_to(const char* at, std::uint32_t line, std::uint32_t column,
                  const CommandReader* reader) {
        column_ = line == 1 ? column_ + column - 1 : column;
        line_ += line - 1;
        pos_ = at;
        previous_ = reader;
    }

    SourceText& src_;
    const std::function<void(ast::Command&)>& on_command_;
    const std::size_t size_;          // of a chunk's stretch
    const std::size_t chunks_count_;  // the last one's stretch is empty or short
    // Chunks claimed but not lowered, at most: one for each reader and the
    // one being lowered. Each holds about four times its text as commands.
    const std::size_t ahead_;

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Chunk> chunks_;
    std::size_t claimed_ = 0, lowered_ = 0;
    bool cancelled_ = false;
    std::vector<std::vector<Batch>> returned_;  // per reader
    std::vector<std::thread> readers_;

    // The lowering's own: where the commands lowered so far end.
    const char* pos_ = src_.begin();
    std::uint32_t line_ = 1, column_ = 1;
    const CommandReader* previous_ = nullptr;  // read the commands before pos_
    std::unique_ptr<CommandReader> own_;
};

}  // namespace

bool parse_parallel(SourceText& src, const std::function<void(ast::Command&)>& on_command,
                    const ParallelReading& how) {
    std::optional<ParallelParse> parse;
    try {
        parse.emplace(src, on_command, how);
    } catch (const std::system_error&) {
        return false;  // nothing read yet
    }
    parse->lower();
    return true;
}

}  // namespace gdl::detail
