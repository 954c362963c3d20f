// Output that appears whole or not at all, for every program that writes
// files (converters, gdlfmt -i, screenshots, simulation logs): each file is
// written to a temporary `<target>.tmp<pid>-<n>` beside its target and
// renamed over it on commit; a file never committed is removed. A target that
// is a device or FIFO (/dev/full, /dev/stdout) is written in place.
//
//     gdl::OutputSet out;
//     out.add("robot.gltf").write(json);
//     out.add("robot.bin").write(bin.data(), bin.size());
//     out.commit();  // both appear, or (on any throw before or in it) neither
#pragma once

#include "gdl/diagnostics.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace gdl {

// A file could not be written (opened, written, flushed or renamed). Its
// message names the target and the system's reason. gdl::run_tool maps it to
// ExitCode::OutputFailed.
class OutputError : public Error {
public:
    using Error::Error;
};

// One file of output. On its own (without an OutputSet) it is never renamed
// into place: use an OutputSet of one to commit it.
class OutputFile {
public:
    // Opens a temporary beside `target`. Throws OutputError.
    explicit OutputFile(std::string target);
    ~OutputFile();  // removes the temporary unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t size);  // throws OutputError
    void write(const std::string& s) { write(s.data(), s.size()); }
    void close();  // flushes; throws OutputError
    // Random access, for a writer that fills parts of the file on several
    // threads: flushes what write() buffered and makes the file `size` bytes
    // long (what is never written reads as zeros). Not for direct outputs:
    // a device or FIFO cannot seek.
    void begin_random_access(std::uint64_t size);
    // Writes at `offset`; safe from several threads at once. Throws OutputError.
    void write_at(std::uint64_t offset, const void* data, std::size_t size);
    const std::string& target() const { return target_; }
    const std::string& temporary() const { return temp_; }
    bool direct() const { return direct_; }  // a device or FIFO, written in place

private:
    friend class OutputSet;
    std::string target_, temp_;
    std::FILE* file_ = nullptr;
    bool committed_ = false;
    bool direct_ = false;  // the target is a device or FIFO: written in place
};

// The files of one output (a .gltf, its .bin and images): renamed together.
// If one rename fails, those already renamed are removed again; an OutputSet
// destroyed without commit() removes every temporary.
class OutputSet {
public:
    OutputFile& add(std::string target);
    // Closes each file, then renames them in order of add. Throws
    // OutputError; then none of the temporaries is left, and the targets
    // renamed before the failure are removed again.
    void commit();

private:
    void remove_temporaries() noexcept;
    std::vector<std::unique_ptr<OutputFile>> files_;
};

}  // namespace gdl
