// aquasim's picture of the walk, fog off and on, against committed
// references: `aquasim --screenshot` runs the same Simulation as headless.
// The walk drawn from gdl2gltf's conversions of the robot and the world
// looks like the walk drawn from their sources.
#include "support.hpp"
#include "test_support.hpp"

#include "gdl/imageio.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

using namespace gdl::viewer::test;

namespace {

constexpr std::size_t kAllowed = 40;

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string binary(const std::string& relative) {
    return quote(std::string(GDL_BINARY_DIR) + "/" + relative);
}

gdl::Image walk_picture(const std::string& dir, const std::string& name, const std::string& extra) {
    const std::string out = dir + "/" + name + ".png";
    REQUIRE(run(quote(std::string(GDL_BINARY_DIR) + "/aquasim/aquasim") +
                " -q --duration 8 --size 480x270" + " --screenshot " + quote(out) + " " + extra) ==
            0);
    return gdl::osg_image_reader().read(out);
}

// The largest difference of any channel of any pixel, and how many pixels
// differ at all: the same size assumed.
std::pair<int, std::size_t> pixel_difference(const gdl::Image& a, const gdl::Image& b) {
    REQUIRE(a.pixels.size() == b.pixels.size());
    const std::size_t c = std::size_t(std::max(a.components, 1));
    int largest = 0;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += c) {
        int d = 0;
        for (std::size_t k = 0; k < c; ++k)
            d = std::max(d, std::abs(int(a.pixels[i + k]) - int(b.pixels[i + k])));
        largest = std::max(largest, d);
        differing += d > 0;
    }
    return {largest, differing};
}

}  // namespace

TEST_CASE("the robot after 8 s of tripod walking renders like its reference, fog off and on") {
    ensure_display();
    const std::string dir = scratch_dir("sim");
    const gdl::Image clear = walk_picture(dir, "walk", "");
    const gdl::Image fog = walk_picture(dir, "walk_fog", "--fog");
    CHECK(differing_pixels(clear, reference("walk", clear)) <= kAllowed);
    CHECK(differing_pixels(fog, reference("walk_fog", fog)) <= kAllowed);
    // The underwater look is not a detail: most of the picture changes.
    CHECK(differing_pixels(clear, fog) > std::size_t(clear.width * clear.height / 2));
}

TEST_CASE("a collision renders like its reference: the torso red against an overhang") {
    ensure_display();
    const std::string dir = scratch_dir("sim-collision");
    const std::string out = dir + "/collision.png";
    REQUIRE(run(binary("aquasim/aquasim") + " -q --duration 19 --size 480x270 --camera 100,10,500" +
                " --terrain " +
                quote(std::string(GDL_SOURCE_DIR) + "/tests/sim/data/overhang.gdl") +
                " --screenshot " + quote(out)) == 0);
    const gdl::Image shot = gdl::osg_image_reader().read(out);
    CHECK(differing_pixels(shot, reference("collision", shot)) <= kAllowed);
}

TEST_CASE(
    "the walk drawn from conversions (--robot robot.glb, --terrain world.glb) looks the same") {
    ensure_display();
    const std::string dir = scratch_dir("sim-converted");
    const std::string models = std::string(GDL_SOURCE_DIR) + "/models";
    REQUIRE(run(binary("converters/gdl2gltf") + " -q " +
                quote(models + "/aquarobot/aquarobot.assembly") + " -o " +
                quote(dir + "/robot.glb")) == 0);
    REQUIRE(run(binary("converters/gdl2gltf") + " -q " + quote(models + "/terrain/world.gdl") +
                " --library " + quote(models + "/aquarobot/materials.gdl") + " --library " +
                quote(models + "/aquarobot/textures.gdl") + " -I " + quote(models + "/aquarobot") +
                " -I " + quote(models + "/terrain") + " -o " + quote(dir + "/world.glb")) == 0);
    // glTF has no level of detail: the conversion holds the most detailed
    // level, so the sources are drawn at that level too.
    const gdl::Image sources = walk_picture(dir, "sources", "--lod 0");
    const gdl::Image converted = walk_picture(
        dir, "converted",
        "--lod 0 --robot " + quote(dir + "/robot.glb") + " --terrain " + quote(dir + "/world.glb"));
    INFO("pixels differing between the sources and the conversions: " << differing_pixels(
             sources, converted));
    CHECK(differing_pixels(sources, converted) <= kAllowed);
    // ... and the level of detail is not a detail at this distance.
    const gdl::Image by_distance = walk_picture(dir, "by_distance", "");
    CHECK(differing_pixels(sources, by_distance) > kAllowed);
}

TEST_CASE("aquasim --robot: a file that is not a conversion of the assembly is an input error") {
    const std::string dir = scratch_dir("sim-robot-errors");
    const std::string models = std::string(GDL_SOURCE_DIR) + "/models";
    REQUIRE(run(binary("converters/gdl2gltf") + " -q " +
                quote(models + "/aquarobot/torso_lodh.gdl") + " --library " +
                quote(models + "/aquarobot/materials.gdl") + " -I " + quote(models + "/aquarobot") +
                " -o " + quote(dir + "/torso.glb")) == 0);
    const std::string aquasim = binary("aquasim/aquasim");
    const std::string log = quote(dir + "/log.txt");
    CHECK(run(aquasim + " --screenshot " + quote(dir + "/x.png") + " --robot " +
              quote(dir + "/torso.glb") + " 2> " + log) == 2);
    CHECK(read_text(dir + "/log.txt").find("no node named 'world'") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/x.png"));
    // Headless simulates an assembly; a converted robot is only drawn.
    CHECK(run(aquasim + " --headless --duration 1 --robot " + quote(dir + "/torso.glb") + " 2> " +
              log) == 1);
    CHECK(run(aquasim + " --screenshot " + quote(dir + "/x.png") + " --lod fine 2> " + log) == 1);
}

namespace {

// Pixels of the follower's translucent cyan (blue and green well above red).
std::size_t cyan_pixels(const gdl::Image& image) {
    std::size_t n = 0;
    const int c = image.components;
    for (std::size_t i = 0; c >= 3 && i + 2 < image.pixels.size(); i += std::size_t(c)) {
        const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
        n += b - r > 64 && g - r > 51;
    }
    return n;
}

}  // namespace

TEST_CASE(
    "with --physics mujoco the window draws MuJoCo's robot over the kinematic one, translucent "
    "cyan, where the two part") {
    ensure_display();
    const std::string dir = scratch_dir("sim-physics");
    const std::string slope = quote(std::string(GDL_SOURCE_DIR) + "/tests/sim/data/slope_10.gdl");
    const gdl::Image kinematic = walk_picture(dir, "kinematic", "--terrain " + slope);
    const gdl::Image both =
        walk_picture(dir, "physics", "--terrain " + slope + " --physics mujoco");
    INFO("cyan pixels: " << cyan_pixels(both) << " with MuJoCo's robot, " << cyan_pixels(kinematic)
                         << " without; differing pixels " << differing_pixels(kinematic, both));
    CHECK(cyan_pixels(kinematic) == 0);
    CHECK(cyan_pixels(both) > 100);
    // The same robot in nearly the same place: a fringe, not a second robot.
    CHECK(differing_pixels(kinematic, both) < std::size_t(both.width * both.height / 20));
}

// (No colon in the name: Catch2's console reporter loops on a long name with
// one when it prints a failure.)
TEST_CASE(
    "aquasim's picture uses llvmpipe's brilinear filter unless GALLIVM_PERF is set, within "
    "4 levels of exact trilinear") {
    ensure_display();
    const std::string dir = scratch_dir("sim_filter");
    auto picture = [&](const std::string& name, const std::string& env) {
        const std::string out = dir + "/" + name + ".png";
        REQUIRE(run(env + " " + binary("aquasim/aquasim") +
                    " -q --duration 8 --size 480x270 --screenshot " + quote(out)) == 0);
        return gdl::osg_image_reader().read(out);
    };
    // Unset: aquasim asks for brilinear. Set and empty: Mesa's exact
    // trilinear, and aquasim leaves it so.
    const gdl::Image fast = picture("fast", "env -u GALLIVM_PERF");
    const gdl::Image exact = picture("exact", "env GALLIVM_PERF=");
    const auto [largest, differing] = pixel_difference(fast, exact);
    // The sand between two mipmap levels: a few levels at most (4 on the
    // bundled walk at 1280x720), nowhere a visible change.
    CHECK(largest <= 4);
    // Under Xvfb the renderer is llvmpipe, which reads the variable: the
    // two filters differ somewhere on the minified sand.
    CHECK(differing > 0);
}

TEST_CASE(
    "measured terrain in UTM coordinates, 500 km out, is drawn as the same terrain at the "
    "origin, the walk's picture the same") {
    ensure_display();
    // A float holds a UTM northing in centimetres only to 32 cm: drawn from
    // its own numbers, the terrain tore through the robot standing on it.
    const std::string dir = scratch_dir("sim_utm");
    const double east = 512000, north = 4100000;  // m
    std::ofstream(dir + "/near.obj") << gdl::test::dem_obj(0, 0, 60, 0.6);
    std::ofstream(dir + "/far.obj") << gdl::test::dem_obj(east, north, 60, 0.6);
    auto at = [](double x, double z) {
        return " --world-unit m --show-feet --start " + std::to_string(x) + "," + std::to_string(z);
    };
    const gdl::Image near =
        walk_picture(dir, "near", "--terrain " + quote(dir + "/near.obj") + at(3000, 3000));
    const gdl::Image far = walk_picture(
        dir, "far",
        "--terrain " + quote(dir + "/far.obj") + at(100 * east + 3000, 100 * north + 3000));
    // 78 pixels of 129,600 differ: red contact points, which the dense
    // truth picks where hundreds of samples tie (sim/README.md, "The
    // start"). Drawn from its own numbers, the far terrain differed over
    // 13,182.
    INFO("pixels differing: " << differing_pixels(near, far));
    CHECK(differing_pixels(near, far) <= 200);
}
