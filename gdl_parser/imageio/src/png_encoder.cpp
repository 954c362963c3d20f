// PNG encoding through libpng, into memory: glTF binaries embed the bytes and
// the writers put them through their own temporary-file-then-rename step.
#include "gdl/diagnostics.hpp"
#include "gdl/imageio.hpp"

#include <png.h>

#include <csetjmp>
#include <string>

namespace gdl {
namespace {

struct Sink {
    std::vector<std::uint8_t>* out;
    std::string error;
};

// Called from libpng's C frames: no C++ exception may cross them, so a
// failure is turned into libpng's own longjmp error path.
void append_bytes(png_structp png, png_bytep data, png_size_t length) {
    auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
    try {
        sink->out->insert(sink->out->end(), data, data + length);
    } catch (const std::exception&) {
        png_error(png, "out of memory");
    }
}

void no_flush(png_structp) {}

void on_png_error(png_structp png, png_const_charp message) {
    static_cast<Sink*>(png_get_io_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
    static const int color_types[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                      PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    if (image.components < 1 || image.components > 4 || image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != std::size_t(image.width) * image.height * image.components)
        throw Error("cannot encode PNG: malformed image");

    std::vector<std::uint8_t> out;
    out.reserve(image.pixels.size() / 2 + 1024);
    Sink sink{&out, {}};
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, on_png_warning);
    if (!png) throw Error("cannot encode PNG: out of memory");
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error("cannot encode PNG: out of memory");
    }
    png_set_write_fn(png, &sink, append_bytes, no_flush);
    png_set_error_fn(png, png_get_error_ptr(png), on_png_error, on_png_warning);
    // Nothing with a destructor is created between here and the last libpng call,
    // so the longjmp back here skips no cleanup.
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw Error("cannot encode PNG: " + sink.error);
    }
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 color_types[image.components - 1], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Level 6 is libpng's default balance; textures are small next to meshes.
    png_set_compression_level(png, 6);
    png_write_info(png, info);
    const std::size_t stride = std::size_t(image.width) * image.components;
    // PNG's first row is the top; gdl::Image's row 0 is the bottom.
    for (int row = image.height - 1; row >= 0; --row)
        png_write_row(png, const_cast<png_bytep>(image.pixels.data() + stride * row));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return out;
}

}  // namespace gdl
