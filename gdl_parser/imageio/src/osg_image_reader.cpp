// gdl::ImageReader over OpenSceneGraph's image plugins.
#include "gdl/diagnostics.hpp"
#include "gdl/imageio.hpp"
#include "sgi_check.hpp"

#include <osg/Image>
#include <osg/Notify>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>

namespace gdl {
namespace {

// OSG prints plugin chatter ("Warning: Could not find plugin...") straight
// to the console; the tools report errors themselves, in one place.
class SilentNotifyHandler : public osg::NotifyHandler {
public:
    void notify(osg::NotifySeverity, const char*) override {}
};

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

// Converts OSG's image (any of the 8- or 16-bit layouts its readers produce)
// to gdl::Image's packed 8-bit rows. OSG keeps row 0 at the bottom, as IRIS GL
// and gdl::Image do, so rows are copied in order.
Image to_gdl_image(const osg::Image& src, const std::string& path) {
    int components = 0;
    bool bgr = false;
    switch (src.getPixelFormat()) {
    case GL_LUMINANCE:
    case GL_ALPHA:
    case GL_RED: components = 1; break;
    case GL_LUMINANCE_ALPHA:
    case GL_RG: components = 2; break;
    case GL_RGB: components = 3; break;
    case GL_BGR:
        components = 3;
        bgr = true;
        break;
    case GL_RGBA: components = 4; break;
    case GL_BGRA:
        components = 4;
        bgr = true;
        break;
    default: throw Error("cannot read image '" + path + "': unsupported pixel layout");
    }
    const GLenum type = src.getDataType();
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT)
        throw Error("cannot read image '" + path + "': unsupported sample type");
    if (src.s() <= 0 || src.t() <= 0 || src.r() != 1)
        throw Error("cannot read image '" + path + "': not a 2D image");

    Image out;
    out.width = src.s();
    out.height = src.t();
    out.components = components;
    out.pixels.resize(std::size_t(out.width) * out.height * components);
    std::uint8_t* dst = out.pixels.data();
    for (int row = 0; row < out.height; ++row) {
        const unsigned char* p = src.data(0, row);
        const std::size_t n = std::size_t(out.width) * components;
        if (type == GL_UNSIGNED_BYTE) {
            std::memcpy(dst, p, n);
        } else {
            // 16-bit PNG or SGI: keep the high byte (native-endian shorts in OSG).
            const auto* s = reinterpret_cast<const std::uint16_t*>(p);
            for (std::size_t i = 0; i < n; ++i) dst[i] = std::uint8_t(s[i] >> 8);
        }
        if (bgr)
            for (std::size_t i = 0; i < n; i += components) std::swap(dst[i], dst[i + 2]);
        dst += n;
    }
    return out;
}

class QuietOsg {
public:
    QuietOsg() : previous_(osg::getNotifyHandler()) {
        osg::setNotifyHandler(new SilentNotifyHandler);
    }
    ~QuietOsg() { osg::setNotifyHandler(previous_.get()); }
    QuietOsg(const QuietOsg&) = delete;
    QuietOsg& operator=(const QuietOsg&) = delete;

private:
    osg::ref_ptr<osg::NotifyHandler> previous_;
};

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
        std::istringstream stream(std::string(bytes.begin(), bytes.end()), std::ios::binary);

        std::lock_guard<std::mutex> lock(mutex_);
        // OSG is silenced only while it decodes (its messages would repeat
        // ours); a program that also draws with OSG (the viewer, the osgDB
        // plugin inside osgconv) keeps its own messages.
        const QuietOsg quiet;
        osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension(ext);
        if (!rw)
            throw Error("cannot read image '" + path + "': no OpenSceneGraph plugin for ." + ext);
        osgDB::ReaderWriter::ReadResult result = rw->readImage(stream);
        if (!result.validImage()) {
            std::string why = result.message();
            throw Error("cannot read image '" + path + "': " +
                        (why.empty() ? std::string("corrupt or truncated ") + ext + " data" : why));
        }
        return to_gdl_image(*result.getImage(), path);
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
