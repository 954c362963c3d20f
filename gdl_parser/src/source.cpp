#include "source.hpp"

#include <algorithm>
#include <cctype>
#include <tuple>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gdl::detail {

namespace {
std::string errno_text(int e) { return std::strerror(e); }

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};
}  // namespace

SourceText SourceText::open(const std::string& path, std::size_t max_bytes) {
    SourceText s;
    s.name_ = path;
    Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (f.fd < 0) throw Error("cannot open '" + path + "': " + errno_text(errno));
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) throw Error("cannot read '" + path + "': " + errno_text(errno));
    if (S_ISDIR(st.st_mode)) throw Error("cannot read '" + path + "': it is a directory");
    if (S_ISREG(st.st_mode)) {
        auto size = static_cast<std::size_t>(st.st_size);
        if (size > max_bytes)
            throw Error("cannot read '" + path + "': " + std::to_string(size) +
                        " bytes is more than the limit of " + std::to_string(max_bytes));
        if (size == 0) return s;
        void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, f.fd, 0);
        if (p == MAP_FAILED) throw Error("cannot map '" + path + "': " + errno_text(errno));
        ::madvise(p, size, MADV_SEQUENTIAL);
        s.data_ = static_cast<const char*>(p);
        s.size_ = s.mapped_ = size;
        return s;
    }
    // A pipe or a device: read it whole, within the limit.
    char buf[65536];
    std::size_t blanks = 0;  // how far the text is known to be blanks only
    bool first_token_seen = false;
    for (;;) {
        ssize_t n = ::read(f.fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error("cannot read '" + path + "': " + errno_text(errno));
        }
        if (n == 0) break;
        if (s.owned_.size() + std::size_t(n) > max_bytes)
            throw Error("cannot read '" + path + "': more than the limit of " +
                        std::to_string(max_bytes) + " bytes");
        s.owned_.append(buf, std::size_t(n));
        // A stream whose first token cannot begin a command (/dev/zero,
        // random bytes) is an error right there: what was read holds it, and
        // reading on to the limit would only fill memory. Looked at once,
        // each byte only until the first token.
        if (!first_token_seen) {
            const auto first = s.owned_.find_first_not_of(" \t\n\r\f\v", blanks);
            if (first == std::string::npos) {
                blanks = s.owned_.size();
            } else {
                first_token_seen = true;
                const unsigned char c = static_cast<unsigned char>(s.owned_[first]);
                if (!std::isalpha(c) && c != '/') break;
            }
        }
    }
    s.data_ = s.owned_.data();
    s.size_ = s.owned_.size();
    return s;
}

SourceText SourceText::from_memory(std::string_view text, std::string name) {
    SourceText s;
    s.name_ = std::move(name);
    s.owned_.assign(text.data(), text.size());
    s.data_ = s.owned_.data();
    s.size_ = s.owned_.size();
    return s;
}

SourceText::SourceText(SourceText&& o) noexcept
    : file_index(o.file_index),
      data_(o.data_),
      size_(o.size_),
      mapped_(o.mapped_),
      released_(o.released_),
      owned_(std::move(o.owned_)),
      name_(std::move(o.name_)),
      cursor_(o.cursor_) {
    if (!mapped_) data_ = owned_.data();
    o.data_ = nullptr;
    o.size_ = o.mapped_ = 0;
}

SourceText::~SourceText() {
    if (mapped_) ::munmap(const_cast<char*>(data_), mapped_);
}

void SourceText::release_before(const char* p) {
    if (!mapped_) return;
    // Every megabyte: the pages read stay counted in the process's memory
    // until released, and a model's memory should be its own (every 4 MiB,
    // a conversion of 180k to 2M triangles peaked 2-3 MB higher; an madvise
    // a megabyte costs nothing measurable).
    constexpr std::size_t chunk = std::size_t(1) << 20;
    const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    std::size_t upto = std::size_t(p - data_) / page * page;
    if (upto < released_ + chunk) return;
    ::madvise(const_cast<char*>(data_) + released_, upto - released_, MADV_DONTNEED);
    released_ = upto;
}

std::pair<std::uint32_t, std::uint32_t> LineCursor::at(const char* text, std::size_t size,
                                                       std::size_t offset) {
    offset = std::min(offset, size);
    if (offset < offset_) {
        offset_ = line_start_ = 0;
        line_ = 1;
    }
    const char* p = text + offset_;
    const std::size_t n = offset - offset_;
    // The newlines counted eight bytes at a time, the last one found by
    // memrchr: a parser asks once per command, a few lines on, where a
    // memchr call per line cost more than the bytes it looked at.
    std::size_t lines = 0, i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t w;
        std::memcpy(&w, p + i, 8);
        w ^= 0x0A0A0A0A0A0A0A0Aull;  // a newline's byte is now zero
        // The high bit of each byte that is zero, exactly (no borrow
        // from a neighbour): 0x7F + (b & 0x7F) carries into bit 7 unless b is 0.
        const std::uint64_t low = (w & 0x7F7F7F7F7F7F7F7Full) + 0x7F7F7F7F7F7F7F7Full;
        const std::uint64_t zero = (~(low | w) & 0x8080808080808080ull) >> 7;
        lines += std::size_t((zero * 0x0101010101010101ull) >> 56);  // its bytes' sum
    }
    for (; i < n; ++i) lines += p[i] == '\n';
    if (lines > 0) {
        line_ += std::uint32_t(lines);
        const auto* last = static_cast<const char*>(::memrchr(p, '\n', n));
        line_start_ = std::size_t(last + 1 - text);
    }
    offset_ = offset;
    return {line_, std::uint32_t(offset - line_start_ + 1)};
}

void LineCursor::seek(std::size_t offset, std::uint32_t line, std::uint32_t column) {
    offset_ = offset;
    line_ = line;
    line_start_ = offset - (column - 1);
}

std::pair<std::string, std::uint32_t> SourceText::line_excerpt(std::size_t offset) const {
    offset = std::min(offset, size_);
    std::size_t b = offset;
    while (b > 0 && data_[b - 1] != '\n') --b;
    std::size_t e = offset;
    while (e < size_ && data_[e] != '\n' && data_[e] != '\r') ++e;
    // A line of megabytes would drown the message: show the part around the column.
    constexpr std::size_t keep = 160;
    if (e - b > keep) {
        std::size_t from = offset > b + keep / 2 ? offset - keep / 2 : b;
        std::size_t to = std::min(e, from + keep);
        return {std::string(data_ + from, to - from), std::uint32_t(offset - from + 1)};
    }
    return {std::string(data_ + b, e - b), std::uint32_t(offset - b + 1)};
}

Diagnostic SourceText::diagnostic(Severity sev, std::size_t offset, std::string message) const {
    Diagnostic d;
    d.severity = sev;
    d.file = name_;
    auto [line, col] = line_column(offset);
    d.line = line;
    d.column = col;
    d.message = std::move(message);
    std::tie(d.source_line, d.caret) = line_excerpt(offset);
    return d;
}

std::string describe_token(const char* p, const char* end) {
    if (p >= end) return "end of file";
    const char* e = p;
    while (e < end && !std::isspace(static_cast<unsigned char>(*e)) && e - p < 40) ++e;
    std::string out = "'";
    for (const char* q = p; q < e; ++q) {
        auto c = static_cast<unsigned char>(*q);
        if (c >= 0x20 && c < 0x7f) {
            out += char(c);
        } else {
            static const char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    if (e < end && !std::isspace(static_cast<unsigned char>(*e))) out += "...";
    out += "'";
    return out;
}

}  // namespace gdl::detail
