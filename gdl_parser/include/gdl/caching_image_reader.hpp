// An ImageReader that decodes each file once. The parser decodes every
// texture at its `deftexture` (to report a bad image at its line); a
// converter writing PNGs, or a viewer making GL textures, needs the pixels
// again. Reading through one CachingImageReader for both keeps them from the
// first decode.
#pragma once

#include "gdl/image.hpp"

#include <map>
#include <mutex>
#include <string>

namespace gdl {

class CachingImageReader : public ImageReader {
public:
    // `inner` does the decoding and must outlive this reader.
    explicit CachingImageReader(const ImageReader& inner) : inner_(inner) {}

    // The image of `path` as `inner` decoded it the first time this path was
    // asked for (the same string: two spellings of one file decode twice).
    // A failure is not kept: it throws what `inner` throws, each time.
    // Safe to call from several threads at once.
    Image read(const std::string& path) const override;

    std::size_t size() const;  // images held

private:
    const ImageReader& inner_;
    mutable std::mutex mutex_;
    mutable std::map<std::string, Image> cache_;
};

}  // namespace gdl
