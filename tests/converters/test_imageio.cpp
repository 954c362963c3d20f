// gdl_imageio: SGI, PNG and JPEG through OpenSceneGraph, rows bottom-up;
// PNG encoding top-down; clear errors (not crashes) on bad files.
#include "support.hpp"

#include "gdl/imageio.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace gdl::test;

namespace {

const std::uint8_t kRed[] = {255, 0, 0}, kGreen[] = {0, 255, 0};

bool pixel_is(const gdl::Image& im, int x, int y, const std::uint8_t* rgb, int tolerance = 0) {
    const std::uint8_t* p = &im.pixels[(std::size_t(y) * im.width + x) * im.components];
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(rgb[c])) > tolerance) return false;
    return true;
}

}  // namespace

TEST_CASE("SGI images read with row 0 at the bottom, RLE and verbatim alike") {
    for (const char* f : {"textures/stripes.rgb", "textures/stripes_verbatim.sgi"}) {
        INFO(f);
        const gdl::Image im = gdl::osg_image_reader().read(data(f));
        REQUIRE(im.width == 4);
        REQUIRE(im.height == 2);
        REQUIRE(im.components == 3);
        CHECK(pixel_is(im, 0, 0, kRed));    // bottom row red
        CHECK(pixel_is(im, 3, 1, kGreen));  // top row green
    }
}

TEST_CASE("SGI luminance and RGBA images keep their channel counts") {
    const gdl::Image bw = gdl::osg_image_reader().read(data("textures/gray.bw"));
    CHECK(bw.components == 1);
    CHECK(int(bw.pixels[0]) == 40);
    CHECK(int(bw.pixels[3]) == 220);
    const gdl::Image rgba = gdl::osg_image_reader().read(data("textures/glass.rgba"));
    CHECK(rgba.components == 4);
    CHECK(int(rgba.pixels[3]) == 255);
    CHECK(int(rgba.pixels[4 * 3 + 3]) == 128);
}

TEST_CASE("PNG and JPEG read bottom row first, like SGI") {
    const gdl::Image png = gdl::osg_image_reader().read(data("textures/stripes.png"));
    CHECK(pixel_is(png, 0, 0, kRed));
    CHECK(pixel_is(png, 0, 1, kGreen));
    const gdl::Image jpg = gdl::osg_image_reader().read(data("textures/stripes.jpg"));
    REQUIRE(jpg.width == 16);
    CHECK(pixel_is(jpg, 8, 2, kRed, 8));
    CHECK(pixel_is(jpg, 8, 13, kGreen, 8));
}

TEST_CASE("an image is decoded by its content, not its file name") {
    const gdl::Image im = gdl::osg_image_reader().read(data("textures/misnamed.rgb"));
    CHECK(pixel_is(im, 0, 0, kRed));
}

TEST_CASE("bad image files are gdl::Error with a reason, never a crash") {
    const std::string dir = scratch_dir("converters/imageio-bad");
    // Truncations of every format, at several lengths.
    for (const char* f : {"textures/stripes.rgb", "textures/stripes_verbatim.sgi",
                          "textures/glass.rgba", "textures/stripes.png", "textures/stripes.jpg"}) {
        std::ifstream in(data(f), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        for (std::size_t cut : {std::size_t(3), std::size_t(60), std::size_t(100), std::size_t(511),
                                bytes.size() - 20, bytes.size() - 1}) {
            if (cut >= bytes.size()) continue;
            const std::string path = dir + "/cut.img";
            std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(cut));
            INFO(f << " cut at " << cut);
            CHECK_THROWS_AS(gdl::osg_image_reader().read(path), gdl::Error);
        }
    }
    CHECK_THROWS_WITH(gdl::osg_image_reader().read(data("textures/not_an_image.rgb")),
                      Catch::Contains("not an SGI, PNG or JPEG image"));
    CHECK_THROWS_WITH(gdl::osg_image_reader().read(data("textures/truncated.rgb")),
                      Catch::Contains("truncated"));
    CHECK_THROWS_WITH(gdl::osg_image_reader().read("tests/converters/data/no_such.rgb"),
                      Catch::Contains("cannot open image"));
}

TEST_CASE("SGI run-length tables pointing outside the file are refused") {
    std::ifstream in(data("textures/stripes.rgb"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[512] = '\x7f';  // first row's offset now far past the end
    const std::string path = scratch_dir("converters/imageio-rle") + "/bad.rgb";
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    CHECK_THROWS_WITH(gdl::osg_image_reader().read(path), Catch::Contains("outside the file"));
}

TEST_CASE("encode_png writes the top row first and reads back identical") {
    for (int components = 1; components <= 4; ++components) {
        gdl::Image im;
        im.width = 3;
        im.height = 2;
        im.components = components;
        for (int i = 0; i < 3 * 2 * components; ++i) im.pixels.push_back(std::uint8_t(i * 11));
        const auto png = gdl::encode_png(im);
        const std::string path = scratch_dir("converters/imageio-png") + "/x.png";
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
        const gdl::Image back = gdl::osg_image_reader().read(path);
        INFO(components << " components");
        CHECK(back.components == components);
        CHECK(back.pixels == im.pixels);
    }
    gdl::Image bad;
    bad.width = 2;
    bad.height = 2;
    bad.components = 3;
    CHECK_THROWS_AS(gdl::encode_png(bad), gdl::Error);
}
