// The entry point of the module libgdl_osg_images.so (osg_images_module.cpp),
// as gdl_imageio calls it: decode `size` bytes of an image of kind `ext`
// ("rgb", "png" or "jpeg") into `out`, or return false with `why` set. Not
// re-entrant: the caller serializes calls (OSG's plugin registry).
#pragma once

#include "gdl/image.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace gdl {

constexpr const char* kOsgImagesModule = "libgdl_osg_images.so";
constexpr const char* kOsgDecodeSymbol = "gdl_osg_decode_image";
using OsgDecodeImage = bool (*)(const char* ext, const std::uint8_t* data, std::size_t size,
                                Image* out, std::string* why);

}  // namespace gdl
