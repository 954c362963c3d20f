// Image decoding and PNG encoding for the tools around the parser.
//
// The reader decodes SGI images (.rgb/.rgba/.bw/.sgi, IRIS GL's own format),
// PNG and JPEG through OpenSceneGraph's plugins. It picks the decoder by the
// file's magic number, not its name, because 1990s model libraries are full
// of `.rgb` files that are something else, and the reverse.
#pragma once

#include "gdl/image.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gdl {

// The process-wide reader. Safe to call from several threads at once: decoding
// is serialized, since OpenSceneGraph's plugin registry is not reliably
// re-entrant while it loads plugins. OSG's own console messages are silenced;
// failures come back as gdl::Error with a one-line reason.
const ImageReader& osg_image_reader();

// Encodes `image` (row 0 at the bottom, as gdl::Image stores it) as a PNG,
// whose first row is the top, so the picture looks the same in any viewer.
// 1, 2, 3 and 4 components map to grey, grey+alpha, RGB and RGBA.
// Throws gdl::Error if the image is malformed (size does not match pixels).
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace gdl
