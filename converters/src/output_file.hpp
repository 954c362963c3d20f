// Output that appears whole or not at all: each file is written to a
// temporary beside its target and renamed over it on commit. A target that
// is a device or FIFO (/dev/full, /dev/stdout) is written in place.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace gdl {

class OutputFile {
public:
    // Opens a temporary beside `target`. Throws OutputError.
    explicit OutputFile(std::string target);
    ~OutputFile();  // removes the temporary unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t size);  // throws OutputError
    void write(const std::string& s) { write(s.data(), s.size()); }
    void close();                                    // flushes; throws OutputError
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
// If one rename fails, those already renamed are removed again.
class OutputSet {
public:
    OutputFile& add(std::string target);
    void commit();  // closes each file, then renames in order of add; throws OutputError

private:
    std::vector<std::unique_ptr<OutputFile>> files_;
};

}  // namespace gdl
