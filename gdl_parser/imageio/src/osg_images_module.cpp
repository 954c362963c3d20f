// The module libgdl_osg_images.so: decoding through OpenSceneGraph's image
// plugins. gdl_imageio loads it the first time an image is decoded
// (gdl/runtime_module.hpp), so a program that converts a model without
// textures never starts OpenSceneGraph. Its one entry point reports failure
// as a reason, not an exception: nothing is thrown across the module's edge.
#include "gdl/image.hpp"
#include "osg_images_module.hpp"

#include <osg/Image>
#include <osg/Notify>
#include <osgDB/DynamicLibrary>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <dlfcn.h>
#include <link.h>

#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace gdl {
namespace {

// OSG prints plugin chatter ("Warning: Could not find plugin...") straight
// to the console; the tools report errors themselves, in one place.
class SilentNotifyHandler : public osg::NotifyHandler {
public:
    void notify(osg::NotifySeverity, const char*) override {}
};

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

// Converts OSG's image (any of the 8- or 16-bit layouts its readers produce)
// to gdl::Image's packed 8-bit rows. OSG keeps row 0 at the bottom, as IRIS GL
// and gdl::Image do, so rows are copied in order. An empty result is why not.
std::string to_gdl_image(const osg::Image& src, Image& out) {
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
    default: return "unsupported pixel layout";
    }
    const GLenum type = src.getDataType();
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT) return "unsupported sample type";
    if (src.s() <= 0 || src.t() <= 0 || src.r() != 1) return "not a 2D image";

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
    return {};
}

// OSG's registry unloads its plugins when the program exits, before the
// leak check of a sanitizer build runs: the plugins' own leaks on corrupt
// files (fuzz/lsan.supp) would then be reported from an unknown module, past
// their suppressions. The plugin stays mapped until the process ends.
void keep_loaded(osgDB::Registry& registry, const char* ext) {
    static std::set<std::string> kept;  // the caller serializes decoding
    if (!kept.insert(ext).second) return;
    osgDB::DynamicLibrary* lib = registry.getLibrary(registry.createLibraryNameForExtension(ext));
    link_map* map = nullptr;
    // OSG keeps the name it searched for; the loader knows the file.
    if (lib && lib->getHandle() && dlinfo(lib->getHandle(), RTLD_DI_LINKMAP, &map) == 0 && map &&
        map->l_name && map->l_name[0] == '/')
        dlopen(map->l_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

std::string decode(const char* ext, const std::uint8_t* data, std::size_t size, Image& out) {
    std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size),
                              std::ios::binary);
    // OSG is silenced only while it decodes (its messages would repeat
    // ours); a program that also draws with OSG (the viewer, the osgDB
    // plugin inside osgconv) keeps its own messages.
    const QuietOsg quiet;
    osgDB::Registry* registry = osgDB::Registry::instance();
    osgDB::ReaderWriter* rw = registry->getReaderWriterForExtension(ext);
    if (!rw) return std::string("no OpenSceneGraph plugin for .") + ext;
    keep_loaded(*registry, ext);
    osgDB::ReaderWriter::ReadResult result = rw->readImage(stream);
    if (!result.validImage()) {
        const std::string why = result.message();
        return why.empty() ? std::string("corrupt or truncated ") + ext + " data" : why;
    }
    return to_gdl_image(*result.getImage(), out);
}

}  // namespace
}  // namespace gdl

extern "C" __attribute__((visibility("default"))) bool gdl_osg_decode_image(
    const char* ext, const std::uint8_t* data, std::size_t size, gdl::Image* out,
    std::string* why) {
    try {
        *why = gdl::decode(ext, data, size, *out);
    } catch (const std::exception& e) {
        *why = e.what();  // std::bad_alloc from a plugin, or OSG's own
    }
    return why->empty();
}
