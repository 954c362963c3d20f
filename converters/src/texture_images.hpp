// Texture images for export: decoded once, resampled to a power of two where
// needed, encoded as PNG.
#pragma once

#include "gdl/export_model.hpp"

namespace gdl {

// Decodes the image of `scene.textures[texture]` with `reader` and encodes it
// as PNG. Throws gdl::Error (with the texture's name and file) on failure.
ExportImage make_export_image(const Scene& scene, int texture, const ImageReader& reader);

// Bilinear resampling of `image` to `width` x `height` (both > 0).
Image resample(const Image& image, int width, int height);

}  // namespace gdl
