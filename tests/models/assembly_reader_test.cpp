// The assembly reader: what it accepts, and every error at its file:line:col.
#include "gdl/assembly.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

// Parses text beside the Aquarobot's parts, so its part files resolve.
gdl::Assembly parse(const std::string& text) {
    return gdl::parse_assembly(text, "t.assembly", "models/aquarobot");
}

// The error the text raises, as "line:column: message".
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const gdl::ParseError& e) {
        CHECK(e.file() == "t.assembly");
        return std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.message();
    }
    return "no error";
}

const std::string kHead = "assembly a\nroot world\n";  // lines 1 and 2

}  // namespace

TEST_CASE("a small assembly reads into frames with their offsets, joints and parts") {
    gdl::Assembly a = parse(kHead +
                            "part pad foot_pad.gdl   # a comment\n"
                            "scs mount world rotate z 90 translate 10 0 0\n"
                            "joint j mount offset 180 limits -10 90 rest 45\n"
                            "attach j pad\n");
    REQUIRE(a.frames.size() == 3);
    CHECK(a.name == "a");
    CHECK(a.frames[1].kind == gdl::FrameKind::Static);
    // Steps walk the frame: turn, then move along the turned X.
    CHECK((a.frames[1].offset.block<3, 1>(0, 3) - gdl::Vec3d(0, 10, 0)).norm() < 1e-12);
    const gdl::AssemblyFrame& j = a.frames[2];
    CHECK(j.kind == gdl::FrameKind::Joint);
    CHECK(j.angle_offset == 180);
    CHECK(j.rest == 45);
    CHECK(j.min == -10);
    CHECK(j.max == 90);
    REQUIRE(j.parts.size() == 1);
    CHECK(a.parts[std::size_t(j.parts[0])].name == "pad");
    gdl::Posture p = gdl::rest_posture(a);
    gdl::Mat4d expect = gdl::translation({0, 10, 0}) * gdl::rotation(2, 90) * gdl::rotation(2, 225);
    CHECK((gdl::world_transforms(a, p)[2] - expect).norm() < 1e-12);
}

TEST_CASE("templates expand per instance with prefixed frame names and substituted parameters") {
    gdl::Assembly a = parse(kHead +
                            "part pad foot_pad.gdl\n"
                            "template leg ANGLE\n"
                            "  scs mount world rotate z $ANGLE translate 5 0 0\n"
                            "  joint knee mount rest -$ANGLE\n"
                            "  attach knee pad\n"
                            "end\n"
                            "instance l1 leg 30\n"
                            "instance l2 leg 60\n");
    REQUIRE(a.frames.size() == 5);
    CHECK(a.frames[a.frame("l2.knee")].parent == a.frame("l2.mount"));
    CHECK(a.frames[a.frame("l2.knee")].rest == -60);
    gdl::Vec3d t = a.frames[a.frame("l1.mount")].offset.block<3, 1>(0, 3);
    CHECK(t.x() == Approx(5 * std::cos(M_PI / 6)));
}

TEST_CASE("the Aquarobot's assembly reads: six legs, a boom, a tether, four lods") {
    gdl::Assembly a = gdl::read_assembly("models/aquarobot/aquarobot.assembly");
    CHECK(a.name == "aquarobot");
    CHECK(a.libraries.size() == 2);
    CHECK(a.lods.size() == 4);
    CHECK(a.lods[a.find_lod("upper_leg")].ranges == std::vector<double>{1, 500, 10000});
    int joints = 0;
    for (const auto& f : a.frames) joints += f.kind == gdl::FrameKind::Joint;
    CHECK(joints == 6 * 3 + 3);
    CHECK(a.frames[a.frame("leg6.foot")].parent ==
          a.frame("robotics"));  // feet hang from the world
}

TEST_CASE("assembly errors are reported at their line and column") {
    CHECK(error_of("root world\n") ==
          "1:1: the file must begin with 'assembly NAME', found 'root'");
    CHECK(error_of("assembly a\n") == "1:1: the assembly has no 'root' frame");
    CHECK(error_of(kHead + "scs m nowhere\n") == "3:7: unknown frame 'nowhere'");
    CHECK(error_of(kHead + "scs m world translate 1 x 3\n") == "3:25: expected y, found 'x'");
    CHECK(error_of(kHead + "scs m world translate 1 2\n") ==
          "3:26: expected z at the end of the line");
    CHECK(error_of(kHead + "scs m world rotate w 3\n") ==
          "3:20: expected an axis x, y or z, found 'w'");
    CHECK(error_of(kHead + "scs m world\nscs m world\n") == "4:5: frame 'm' is already defined");
    CHECK(error_of(kHead + "part p missing.gdl\n") == "3:8: cannot find file 'missing.gdl'");
    CHECK(error_of(kHead + "attach world nothing\n") == "3:14: unknown part or lod 'nothing'");
    CHECK(error_of(kHead + "joint j world rest nan\n") ==
          "3:20: expected an angle in degrees, found 'nan'");
    CHECK(error_of(kHead + "joint j world limits 0 10 rest 20\n") ==
          "3:7: the rest angle of 'j' is outside its limits");
    CHECK(error_of(kHead + "joint j world spin 3\n") ==
          "3:15: expected 'offset', 'limits' or 'rest', found 'spin'");
    CHECK(error_of(kHead + "part p foot_pad.gdl\nlod d 1 5 : p p\n") ==
          "4:1: a lod of 2 parts needs 3 ranges, found 2");
    CHECK(error_of(kHead + "part p foot_pad.gdl\nlod d 5 1 : p\n") ==
          "4:9: lod ranges must ascend");
    CHECK(error_of(kHead + "scs m world rotate z $A\n") == "3:22: '$' outside a template");
    CHECK(error_of(kHead + "template t A\n  scs m world rotate z $B\nend\ninstance i t 1\n") ==
          "4:24: unknown template parameter '$B' (in instance i)");
    CHECK(error_of(kHead + "template t A\n  scs m world\n") == "3:1: template 't' has no 'end'");
    CHECK(error_of(kHead + "template t A\nend\ninstance i t\n") ==
          "5:1: template 't' takes 1 arguments, found 0");
    CHECK(error_of(kHead + "frobnicate\n") == "3:1: unknown statement 'frobnicate'");
    CHECK(error_of(kHead + "scs m world translate 1 2 3 extra\n") ==
          "3:29: expected 'translate' or 'rotate', found 'extra'");
    CHECK(error_of(kHead + "library \"unterminated\n") == "3:9: unterminated string");
}

TEST_CASE("an assembly error carries the source line for the caret display") {
    try {
        parse(kHead + "scs m nowhere\n");
        FAIL("no error");
    } catch (const gdl::ParseError& e) {
        CHECK(e.diagnostic().source_line == "scs m nowhere");
        CHECK(std::string(e.what()).find("t.assembly:3:7: error: unknown frame 'nowhere'") == 0);
    }
}

TEST_CASE("a statement cut short is an error at the end of its line, never a crash") {
    // Each of these once read past the end of the line (a segfault in gdl2gltf).
    CHECK(error_of(kHead + "scs\n") == "3:4: expected a frame name at the end of the line");
    CHECK(error_of(kHead + "part\n") == "3:5: expected a part name at the end of the line");
    CHECK(error_of(kHead + "attach\n") == "3:7: expected a frame name at the end of the line");
    CHECK(error_of(kHead + "lod\n") == "3:4: expected a lod name at the end of the line");
    CHECK(error_of(kHead + "instance\n") ==
          "3:9: expected an instance name at the end of the line");
    CHECK(error_of(kHead + "scs a\n") ==
          "3:6: expected the parent frame's name at the end of the line");
    CHECK(error_of(kHead + "joint j\n") ==
          "3:8: expected the parent frame's name at the end of the line");
    CHECK(error_of(kHead + "free f\n") ==
          "3:7: expected the parent frame's name at the end of the line");
    CHECK(error_of(kHead + "instance i\n") ==
          "3:11: expected a template name at the end of the line");
    CHECK(error_of(kHead + "joint j world limits 1\n") ==
          "3:23: expected the upper limit in degrees at the end of the line");
    CHECK(error_of(kHead + "scs a world rotate\n") ==
          "3:19: expected an axis x, y or z at the end of the line");
}
