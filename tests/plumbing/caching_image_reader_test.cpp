// gdl::CachingImageReader (gdl/caching_image_reader.hpp): each texture is
// decoded once, however often the parser and the exporter ask for it.
#include "gdl/caching_image_reader.hpp"
#include "gdl/export_model.hpp"
#include "gdl/imageio.hpp"
#include "gdl/session.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <set>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

// The real decoder, with a count of the decodes it does.
class CountingReader : public gdl::ImageReader {
public:
    gdl::Image read(const std::string& path) const override {
        ++decodes;
        return gdl::osg_image_reader().read(path);
    }
    mutable std::atomic<int> decodes{0};
};

// Loads tests/converters/data/textures.gdl (eight textures, each used) and
// flattens it for export, both through `images`.
void load_and_export(const gdl::ImageReader& images) {
    gdl::LoadOptions load;
    load.images = &images;
    gdl::Diagnostics diagnostics;
    const gdl::Scene scene =
        gdl::load_scene("tests/converters/data/textures.gdl", {}, load, &diagnostics);
    REQUIRE(scene.textures.size() == 8);
    gdl::ExportOptions options;
    options.images = &images;
    const gdl::ExportModel model = gdl::build_export_model(scene, options, diagnostics);
    CHECK(model.images.size() == 8);
}

}  // namespace

TEST_CASE("loading and exporting through the cache decodes each texture once",
          "[plumbing][images]") {
    CountingReader uncached;
    load_and_export(uncached);
    CHECK(uncached.decodes == 16);  // at each deftexture, then again for the PNGs

    CountingReader inner;
    gdl::CachingImageReader cached(inner);
    load_and_export(cached);
    CHECK(inner.decodes == 8);
    CHECK(cached.size() == 8);
}

TEST_CASE("a cached image is the first decode's, even after its file changes or goes",
          "[plumbing][images]") {
    const std::string dir = scratch_dir("plumbing/cache");
    const std::string path = dir + "/checker.rgb";
    fs::copy_file("tests/converters/data/textures/checker.rgb", path);
    gdl::CachingImageReader cached(gdl::osg_image_reader());
    const gdl::Image first = cached.read(path);
    REQUIRE(first.width > 0);
    fs::copy_file("tests/converters/data/textures/gray.bw", path,
                  fs::copy_options::overwrite_existing);
    const gdl::Image after_change = cached.read(path);
    fs::remove(path);
    const gdl::Image after_removal = cached.read(path);
    for (const gdl::Image* i : {&after_change, &after_removal}) {
        CHECK(i->width == first.width);
        CHECK(i->height == first.height);
        CHECK(i->components == first.components);
        CHECK(i->pixels == first.pixels);
    }
}

TEST_CASE("a failed decode is not cached: it fails each time, and succeeds once the file is good",
          "[plumbing][images]") {
    const std::string dir = scratch_dir("plumbing/cache-failure");
    const std::string path = dir + "/later.rgb";
    gdl::CachingImageReader cached(gdl::osg_image_reader());
    CHECK_THROWS_AS(cached.read(path), gdl::Error);
    CHECK_THROWS_AS(cached.read(path), gdl::Error);
    CHECK(cached.size() == 0);
    fs::copy_file("tests/converters/data/textures/checker.rgb", path);
    CHECK(cached.read(path).width > 0);
    CHECK(cached.size() == 1);
}
