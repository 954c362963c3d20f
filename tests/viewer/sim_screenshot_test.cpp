// aquasim's picture of the walk, fog off and on, against committed
// references: `aquasim --screenshot` runs the same Simulation as headless.
#include "support.hpp"

#include "gdl/imageio.hpp"

#include <catch2/catch.hpp>

using namespace gdl::viewer::test;

namespace {

constexpr std::size_t kAllowed = 40;

gdl::Image walk_picture(const std::string& dir, const std::string& name, const std::string& extra) {
    const std::string out = dir + "/" + name + ".png";
    REQUIRE(run(quote(std::string(GDL_BINARY_DIR) + "/sim/tools/aquasim") +
                " -q --duration 8 --size 480x270" + " --screenshot " + quote(out) + " " + extra) ==
            0);
    return gdl::osg_image_reader().read(out);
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
