// Decoded images, and the interface the parser uses to check and read them.
// The parser library itself decodes nothing: `gdl_imageio` provides a reader
// over OpenSceneGraph's image plugins (SGI .rgb/.rgba/.bw/.sgi, PNG, JPEG).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gdl {

struct Image {
    int width = 0;
    int height = 0;
    int components = 0;  // 1 (luminance), 2 (luminance + alpha), 3 (RGB), 4 (RGBA)
    // 8 bits per component, rows packed, row 0 at the bottom (IRIS GL's order).
    std::vector<std::uint8_t> pixels;
};

class ImageReader {
public:
    virtual ~ImageReader() = default;
    // Decodes the file. Throws gdl::Error with a one-line reason when it
    // cannot be read or is not an image this reader understands.
    virtual Image read(const std::string& path) const = 0;
};

}  // namespace gdl
