// gdl::ImageReader over OpenSceneGraph's image plugins. The file is read and
// checked here; OSG decodes it in the module libgdl_osg_images.so, loaded on
// the first image (osg_images_module.cpp).
#include "gdl/diagnostics.hpp"
#include "gdl/imageio.hpp"
#include "gdl/runtime_module.hpp"
#include "osg_images_module.hpp"
#include "sgi_check.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>

namespace gdl {
namespace {

// The plugin that decodes a file is chosen by content: OSG would go by the
// extension and fail with no reason on a misnamed file.
const char* decoder_extension(const std::array<unsigned char, 8>& magic, std::size_t got) {
    if (got >= 2 && magic[0] == 0x01 && magic[1] == 0xDA) return "rgb";  // SGI, big-endian 474
    if (got >= 8 && std::memcmp(magic.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "png";
    if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return "jpeg";
    return nullptr;
}

// A whole JPEG ends with the end-of-image marker (some writers pad after it).
bool has_jpeg_end(const std::vector<std::uint8_t>& f) {
    const std::size_t from = f.size() > 64 ? f.size() - 64 : 0;
    for (std::size_t i = f.size(); i-- > from + 1;)
        if (f[i - 1] == 0xFF && f[i] == 0xD9) return true;
    return false;
}

// Pixels an image may declare. The plugins allocate what the header says
// before decoding (OSG's JPEG reader in an int that overflows), so a header
// of a few bytes could ask for gigabytes; texture images are far smaller.
constexpr std::uint32_t kMaxSide = 16384;
constexpr std::uint64_t kMaxPixels = std::uint64_t(1) << 26;  // 8192 x 8192

std::uint32_t be16(const std::uint8_t* p) { return std::uint32_t(p[0]) << 8 | p[1]; }
std::uint32_t be32(const std::uint8_t* p) { return be16(p) << 16 | be16(p + 2); }

// The size a JPEG's frame header (SOFn) declares, found as libjpeg finds it:
// junk before a marker and fill bytes are skipped. False if there is none
// (libjpeg then fails on its own).
bool jpeg_size(const std::vector<std::uint8_t>& f, std::uint32_t& w, std::uint32_t& h) {
    const std::size_t n = f.size();
    for (std::size_t i = 2;;) {
        while (i < n && f[i] != 0xFF) ++i;
        while (i < n && f[i] == 0xFF) ++i;
        if (i >= n) return false;
        const std::uint8_t m = f[i++];
        if (m == 0x00 || m == 0x01 || (m >= 0xD0 && m <= 0xD8)) continue;  // no length
        if (m == 0xD9 || m == 0xDA) return false;  // end of image, or a scan before any frame
        if (i + 2 > n) return false;
        if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
            if (i + 7 > n) return false;  // length, precision, height, width
            h = be16(&f[i + 3]);
            w = be16(&f[i + 5]);
            return true;
        }
        i += be16(&f[i]);
    }
}

// Why an image is too large to decode, or empty.
std::string size_problem(const char* ext, const std::vector<std::uint8_t>& f) {
    std::uint32_t w = 0, h = 0;
    if (std::strcmp(ext, "rgb") == 0 && f.size() >= 10) {
        w = be16(&f[6]);
        h = be16(&f[8]);
    } else if (std::strcmp(ext, "png") == 0 && f.size() >= 24 &&
               std::memcmp(&f[12], "IHDR", 4) == 0) {
        w = be32(&f[16]);
        h = be32(&f[20]);
    } else if (std::strcmp(ext, "jpeg") == 0 && !jpeg_size(f, w, h)) {
        return {};
    }
    if (w <= kMaxSide && h <= kMaxSide && std::uint64_t(w) * h <= kMaxPixels) return {};
    return std::to_string(w) + " x " + std::to_string(h) + " pixels, more than the limit of " +
           std::to_string(kMaxSide) + " per side and " + std::to_string(kMaxPixels) + " in all";
}

class OsgImageReader : public ImageReader {
public:
    OsgImageReader() = default;

    Image read(const std::string& path) const override {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error("cannot open image '" + path + "'");
        // Images are small next to meshes: reading them whole lets the SGI
        // check see the file and OSG decode from memory.
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
        if (in.bad()) throw Error("cannot read image '" + path + "'");
        std::array<unsigned char, 8> magic{};
        const std::size_t got = std::min(bytes.size(), magic.size());
        std::copy(bytes.begin(), bytes.begin() + std::ptrdiff_t(got), magic.begin());
        const char* ext = decoder_extension(magic, got);
        if (!ext) throw Error("cannot read image '" + path + "': not an SGI, PNG or JPEG image");
        if (std::strcmp(ext, "rgb") == 0) {
            const std::string problem = sgi_problem(bytes);
            if (!problem.empty()) throw Error("cannot read image '" + path + "': " + problem);
        }
        const std::string too_large = size_problem(ext, bytes);
        if (!too_large.empty()) throw Error("cannot read image '" + path + "': " + too_large);
        if (std::strcmp(ext, "jpeg") == 0 && !has_jpeg_end(bytes))
            // libjpeg pads a truncated file with grey and calls it a warning.
            throw Error("cannot read image '" + path + "': truncated JPEG data");
        std::lock_guard<std::mutex> lock(mutex_);
        const auto decode = runtime_module_function<OsgDecodeImage>(
            kOsgImagesModule, kOsgDecodeSymbol, "cannot read image '" + path + "'");
        Image image;
        std::string why;
        if (!decode(ext, bytes.data(), bytes.size(), &image, &why))
            throw Error("cannot read image '" + path + "': " + why);
        return image;
    }

private:
    mutable std::mutex mutex_;
};

}  // namespace

const ImageReader& osg_image_reader() {
    static const OsgImageReader reader;
    return reader;
}

}  // namespace gdl
