#include "texture_images.hpp"

#include "gdl/imageio.hpp"

#include <algorithm>
#include <cmath>

namespace gdl {
namespace {

int next_power_of_two(int n) {
    int p = 1;
    while (p < n) p <<= 1;
    return p;
}

// Texture names become parts of file names beside a .gltf or .obj.
std::string file_safe(const std::string& name) {
    std::string out;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
        out += ok ? c : '_';
    }
    if (out.empty() || out[0] == '.') out.insert(out.begin(), 't');
    return out;
}

}  // namespace

Image resample(const Image& src, int width, int height) {
    Image out;
    out.width = width;
    out.height = height;
    out.components = src.components;
    out.pixels.resize(std::size_t(width) * height * src.components);
    const int c = src.components;
    for (int y = 0; y < height; ++y) {
        // Pixel centres map onto pixel centres, so a uniform image stays uniform.
        const double fy =
            std::clamp((y + 0.5) * src.height / height - 0.5, 0.0, double(src.height - 1));
        const int y0 = int(fy), y1 = std::min(y0 + 1, src.height - 1);
        const double wy = fy - y0;
        for (int x = 0; x < width; ++x) {
            const double fx =
                std::clamp((x + 0.5) * src.width / width - 0.5, 0.0, double(src.width - 1));
            const int x0 = int(fx), x1 = std::min(x0 + 1, src.width - 1);
            const double wx = fx - x0;
            auto at = [&](int px, int py, int k) {
                return double(src.pixels[(std::size_t(py) * src.width + px) * c + k]);
            };
            for (int k = 0; k < c; ++k) {
                const double top = at(x0, y0, k) * (1 - wx) + at(x1, y0, k) * wx;
                const double bottom = at(x0, y1, k) * (1 - wx) + at(x1, y1, k) * wx;
                out.pixels[(std::size_t(y) * width + x) * c + k] =
                    std::uint8_t(std::lround(top * (1 - wy) + bottom * wy));
            }
        }
    }
    return out;
}

ExportImage make_export_image(const Scene& scene, int texture, const ImageReader& reader) {
    const Texture& t = scene.textures.at(std::size_t(texture));
    Image image;
    try {
        image = reader.read(t.path.empty() ? t.file : t.path);
    } catch (const Error& e) {
        throw Error("texture '" + t.name + "': " + e.what());
    }
    // IRIS GL's texdef2d scaled images to powers of two; glTF viewers need
    // them for REPEAT wrapping and mipmaps (the validator flags the others).
    const int w = next_power_of_two(image.width), h = next_power_of_two(image.height);
    if (w != image.width || h != image.height) image = resample(image, w, h);

    ExportImage out;
    out.texture = texture;
    out.name = file_safe(t.name);
    out.width = image.width;
    out.height = image.height;
    out.components = image.components;
    if (image.components == 2 || image.components == 4) {
        for (std::size_t i = image.components - 1; i < image.pixels.size(); i += image.components)
            if (image.pixels[i] != 255) {
                out.translucent = true;
                break;
            }
    }
    out.png = encode_png(image);
    return out;
}

}  // namespace gdl
