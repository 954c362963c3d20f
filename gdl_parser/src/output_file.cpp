#include "gdl/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace gdl {
namespace {

std::string reason() { return std::strerror(errno); }

std::string temporary_name(const std::string& target) {
    // Unique across threads and processes, in the target's directory so the
    // rename stays on one file system and is atomic.
    static std::atomic<unsigned> counter{0};
    return target + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
}

}  // namespace

OutputFile::OutputFile(std::string target) : target_(std::move(target)) {
    // A device or FIFO (/dev/full, /dev/stdout) is written in place: renaming
    // a temporary over it would replace the device node with a regular file
    // (and never report a full disk).
    struct stat st {};
    direct_ = ::stat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
    temp_ = direct_ ? target_ : temporary_name(target_);
    file_ = std::fopen(temp_.c_str(), "wb");
    if (!file_) throw OutputError("cannot write '" + target_ + "': " + reason());
    // Big writes go straight through; small ones batch in a 1 MiB buffer.
    std::setvbuf(file_, nullptr, _IOFBF, std::size_t(1) << 20);
}

OutputFile::~OutputFile() {
    if (file_) std::fclose(file_);
    if (!committed_ && !direct_) std::remove(temp_.c_str());
}

void OutputFile::write(const void* data, std::size_t size) {
    if (size == 0) return;
    if (!file_ || std::fwrite(data, 1, size, file_) != size)
        throw OutputError("cannot write '" + target_ + "': " + reason());
}

void OutputFile::begin_random_access(std::uint64_t size) {
    if (!file_ || direct_ || std::fflush(file_) != 0 ||
        ::ftruncate(::fileno(file_), off_t(size)) != 0)
        throw OutputError("cannot write '" + target_ + "': " + reason());
}

void OutputFile::write_at(std::uint64_t offset, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    const int fd = ::fileno(file_);
    while (size > 0) {
        const ssize_t n = ::pwrite(fd, p, size, off_t(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n == 0) errno = EIO;
        if (n <= 0) throw OutputError("cannot write '" + target_ + "': " + reason());
        p += n;
        offset += std::uint64_t(n);
        size -= std::size_t(n);
    }
}

void OutputFile::close() {
    if (!file_) return;
    const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
    const int saved = errno;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) {
        errno = ok ? errno : saved;
        throw OutputError("cannot write '" + target_ + "': " + reason());
    }
}

OutputFile& OutputSet::add(std::string target) {
    files_.push_back(std::make_unique<OutputFile>(std::move(target)));
    return *files_.back();
}

void OutputSet::commit() {
    try {
        for (auto& f : files_) f->close();
    } catch (const OutputError&) {
        remove_temporaries();
        throw;
    }
    for (std::size_t i = 0; i < files_.size(); ++i) {
        OutputFile& f = *files_[i];
        if (f.direct_) {
            f.committed_ = true;
            continue;
        }
        if (std::rename(f.temp_.c_str(), f.target_.c_str()) != 0) {
            const std::string why = reason();
            for (std::size_t j = 0; j < i; ++j)
                if (!files_[j]->direct_) std::remove(files_[j]->target_.c_str());
            remove_temporaries();
            throw OutputError("cannot write '" + f.target_ + "': " + why);
        }
        f.committed_ = true;
    }
}

// A failed commit leaves nothing behind at once, not only when the set is
// destroyed: a caller that reports the error and goes on (a batch) must not
// leave temporaries lying about meanwhile.
void OutputSet::remove_temporaries() noexcept {
    for (auto& f : files_)
        if (!f->committed_ && !f->direct_) std::remove(f->temp_.c_str());
}

}  // namespace gdl
