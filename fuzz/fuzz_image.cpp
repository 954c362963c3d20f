// libFuzzer target: the texture image path, gdl::osg_image_reader() (SGI
// check, then OpenSceneGraph's rgb, png and jpeg plugins chosen by magic
// number), and the PNG encoder over what it decoded.
//
// The reader takes a path, so the bytes go to a file on /dev/shm first. The
// contract: gdl::Error with a reason, or an image whose pixel count matches
// its size; the PNG encoding of that image succeeds.
#include "scene_checks.hpp"

#include "gdl/imageio.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = gdl::fuzz::scratch_dir() + "/image";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    gdl::fuzz::require(f != nullptr, "scratch file opens");
    gdl::fuzz::require(std::fwrite(data, 1, size, f) == size && std::fclose(f) == 0,
                       "scratch file written");
    gdl::Image image;
    try {
        image = gdl::osg_image_reader().read(path);
    } catch (const gdl::Error& e) {
        gdl::fuzz::require(e.what()[0] != '\0', "a read error has a reason");
        // The decoders are a module: one that does not load would make every
        // input a clean error, and the run would fuzz nothing of them.
        gdl::fuzz::require(std::strstr(e.what(), "cannot load the module") == nullptr,
                           "the decoding module loads");
        return 0;
    }
    gdl::fuzz::require(image.width > 0 && image.height > 0, "a decoded image has a size");
    gdl::fuzz::require(image.components >= 1 && image.components <= 4, "1 to 4 components");
    gdl::fuzz::require(image.pixels.size() == std::size_t(image.width) * std::size_t(image.height) *
                                                  std::size_t(image.components),
                       "pixels match width * height * components");
    const std::vector<std::uint8_t> png = gdl::encode_png(image);
    gdl::fuzz::require(png.size() > 8, "the PNG encoding has content");
    return 0;
}
