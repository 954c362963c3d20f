// gdl2gltf ROBOT.assembly -o robot.urdf / robot.xml: the Aquarobot as ROS and
// MuJoCo read it. check_urdf (urdfdom's own tool) and urdfdom's parser read
// the URDF; MuJoCo 2.2.2's compiler (mj_loadXML) reads the MJCF. Both must
// put every frame where the .glb of the same assembly puts its node.
#include "support.hpp"

#include "gdl/assembly.hpp"
#include "gdl/scene_geometry.hpp"

#include <catch2/catch.hpp>

#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace gdl::test;

namespace {

const char* const kAssembly = "models/aquarobot/aquarobot.assembly";
constexpr double kPi = 3.14159265358979323846;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Each frame's origin as the .glb places it, turned Z up (a quarter turn
// about X), metres: where a robot description must put the frame's link.
// The .glb goes beside `model`.
std::map<std::string, gdl::Vec3d> glb_origins_z_up(const std::string& model) {
    const std::string glb = (std::filesystem::path(model).parent_path() / "aquarobot.glb").string();
    const RunResult r = run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(glb));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = read_gltf_json(glb);
    REQUIRE(j["asset"]["extras"]["gdl"]["unit"] == "m");  // converted from the assembly's cm
    std::map<std::string, gdl::Vec3d> out;
    for (const auto& [name, m] : gltf_world_matrices(j)) {
        const gdl::Vec3d p = m.topRightCorner<3, 1>();
        out[name] = gdl::Vec3d(p.x(), -p.z(), p.y());
    }
    return out;
}

// gdl2gltf's export of the Aquarobot to `file` in a fresh scratch directory.
std::string export_robot(const std::string& scratch, const std::string& file) {
    const std::string path = scratch_dir(scratch) + "/" + file;
    const RunResult r = run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(path));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return path;
}

Eigen::Isometry3d pose_of(const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
    t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
    return t;
}

}  // namespace

TEST_CASE(
    "an assembly exports as URDF that check_urdf accepts, each frame a link where the "
    ".glb puts it",
    "[robot][urdf][cli]") {
    const gdl::Assembly assembly = gdl::read_assembly(kAssembly);
    const std::string urdf = export_robot("converters/robot-urdf", "robot.urdf");
    const std::string dir = std::filesystem::path(urdf).parent_path().string();
    CHECK(std::filesystem::is_regular_file(dir + "/robot/foot_pad.stl"));
    CHECK(std::filesystem::is_regular_file(dir + "/robot/torso_h.stl"));

    const RunResult check = run("check_urdf " + quote(urdf));
    INFO(check.output);
    REQUIRE(check.exit_code == 0);
    CHECK(check.output.find("root Link: world") != std::string::npos);

    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf);
    REQUIRE(model);
    const auto origins = glb_origins_z_up(urdf);

    // Forward kinematics in the rest posture: each joint at its rest angle.
    const gdl::Posture rest_angles = gdl::rest_posture(assembly);
    std::map<std::string, Eigen::Isometry3d> world;
    std::function<Eigen::Isometry3d(const std::string&)> place = [&](const std::string& link) {
        if (auto it = world.find(link); it != world.end()) return it->second;
        const urdf::LinkConstSharedPtr l = model->getLink(link);
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        if (l->parent_joint) {
            const urdf::Joint& j = *l->parent_joint;
            t = place(j.parent_link_name) * pose_of(j.parent_to_joint_origin_transform);
            if (j.type == urdf::Joint::REVOLUTE && assembly.find_frame(j.name) >= 0) {
                const double rest = rest_angles.angle(assembly, j.name) * kPi / 180;
                t.rotate(Eigen::AngleAxisd(rest, Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z)));
            }
        }
        return world[link] = t;
    };

    for (const gdl::AssemblyFrame& f : assembly.frames) {
        INFO("frame " << f.name);
        REQUIRE(model->getLink(f.name));
        const Eigen::Vector3d p = place(f.name).translation();
        CHECK((p - origins.at(f.name)).norm() < 1e-6);  // metres
        if (f.kind == gdl::FrameKind::Joint) {
            const urdf::JointConstSharedPtr j = model->getJoint(f.name);
            REQUIRE(j);
            CHECK(j->type == urdf::Joint::REVOLUTE);
            CHECK(j->limits->lower == Approx(f.min * kPi / 180).margin(1e-8));
            CHECK(j->limits->upper == Approx(f.max * kPi / 180).margin(1e-8));
        }
    }
    // The knee's limits in radians, as a user reads them: 0 .. pi.
    CHECK(model->getJoint("leg3.knee")->limits->upper == Approx(kPi));
    // The ball joint's stand-in: two revolute joints of +-30 degrees.
    const urdf::JointConstSharedPtr tilt = model->getJoint("leg4.foot.tilt_y");
    REQUIRE(tilt);
    CHECK(tilt->parent_link_name == "leg4.foot.tilt_x");
    CHECK(tilt->limits->upper == Approx(kPi / 6));
    CHECK(model->getJoint("leg4.foot.tilt_x")->parent_link_name == "leg4.ankle");
    CHECK(model->getJoint("body")->type == urdf::Joint::FLOATING);
    // Masses from the parts' solids: the torso, a pad.
    CHECK(model->getLink("body")->inertial->mass > 100);
    CHECK(model->getLink("leg1.foot")->inertial->mass > 1);
}

TEST_CASE(
    "an assembly exports as MJCF that MuJoCo compiles, each frame a body where the .glb "
    "puts it",
    "[robot][mjcf][cli]") {
    const std::string xml = export_robot("converters/robot-mjcf", "robot.xml");
    char error[1000] = "";
    mjModel* m = mj_loadXML(xml.c_str(), nullptr, error, sizeof error);
    INFO(error);
    REQUIRE(m != nullptr);
    const gdl::Assembly assembly = gdl::read_assembly(kAssembly);
    mjData* d = mj_makeData(m);
    mj_forward(m, d);
    const auto origins = glb_origins_z_up(xml);

    SECTION("every frame is a body at its .glb position (within 1 micrometre)") {
        for (const gdl::AssemblyFrame& f : assembly.frames) {
            INFO("frame " << f.name);
            const int b = f.parent < 0 ? 0 : mj_name2id(m, mjOBJ_BODY, f.name.c_str());
            REQUIRE(b >= 0);
            const Eigen::Vector3d p(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
            CHECK((p - origins.at(f.name)).norm() < 1e-6);
        }
    }

    SECTION("joints: the body free, leg joints hinges in radians, pads on 30-degree balls") {
        const int body = mj_name2id(m, mjOBJ_JOINT, "body");
        REQUIRE(body >= 0);
        CHECK(m->jnt_type[body] == mjJNT_FREE);
        CHECK(m->body_parentid[m->jnt_bodyid[body]] == 0);
        int hinges = 0, balls = 0;
        for (const gdl::AssemblyFrame& f : assembly.frames) {
            const int j = mj_name2id(m, mjOBJ_JOINT, f.name.c_str());
            if (f.kind == gdl::FrameKind::Joint) {
                INFO("joint " << f.name);
                REQUIRE(j >= 0);
                CHECK(m->jnt_type[j] == mjJNT_HINGE);
                CHECK(m->jnt_range[2 * j] == Approx(f.min * kPi / 180).margin(1e-8));
                CHECK(m->jnt_range[2 * j + 1] == Approx(f.max * kPi / 180).margin(1e-8));
                // qpos0 is the rest posture, in the assembly's angles.
                CHECK(m->qpos0[m->jnt_qposadr[j]] == Approx(f.rest * kPi / 180).margin(1e-8));
                ++hinges;
            }
            if (f.has_tilt_limit) {
                REQUIRE(j >= 0);
                CHECK(m->jnt_type[j] == mjJNT_BALL);
                CHECK(m->jnt_limited[j] == 1);
                CHECK(m->jnt_range[2 * j + 1] == Approx(30 * kPi / 180));
                // The pad turns freely (the terrain orients it): damped far
                // less than the leg joints, so it does not turn with its shank.
                CHECK(m->dof_damping[m->jnt_dofadr[j]] == Approx(1));
                ++balls;
            }
        }
        CHECK(hinges == 21);  // 6 legs x 3, the boom's 3
        CHECK(balls == 6);
    }

    SECTION("a position actuator on each leg joint") {
        CHECK(m->nu == 21);
        for (int leg = 1; leg <= 6; ++leg)
            for (const char* joint : {"shoulder", "hip", "knee"}) {
                const std::string name = "leg" + std::to_string(leg) + "." + joint;
                const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
                INFO(name);
                REQUIRE(a >= 0);
                CHECK(m->actuator_trnid[2 * a] == mj_name2id(m, mjOBJ_JOINT, name.c_str()));
                CHECK(m->actuator_gainprm[a * mjNGAIN] == Approx(100000));
            }
    }

    SECTION("pads and limbs collide, the rest does not; the robot stands on the floor") {
        int colliding = 0;
        for (int g = 0; g < m->ngeom; ++g) colliding += m->geom_contype[g] != 0;
        CHECK(colliding == 1 + 6 * 4);  // the floor, and per leg 3 limbs and a pad
        const double mass = mj_getTotalmass(m);
        CHECK(mass > 300);
        CHECK(mass < 1500);
        // Two seconds holding the rest posture: the body stays up, within 1 cm.
        const int body = mj_name2id(m, mjOBJ_BODY, "body");
        const double start = d->xpos[3 * body + 2];
        for (int u = 0; u < m->nu; ++u)
            d->ctrl[u] = m->qpos0[m->jnt_qposadr[m->actuator_trnid[2 * u]]];
        while (d->time < 2.0) mj_step(m, d);
        CHECK(std::fabs(d->xpos[3 * body + 2] - start) < 0.01);
        // The pads stand on their soles (3 cm below the ball joints), sunk
        // into the floor by less than 3 mm.
        for (int leg = 1; leg <= 6; ++leg) {
            const std::string pad = "leg" + std::to_string(leg) + ".foot";
            const int p = mj_name2id(m, mjOBJ_BODY, pad.c_str());
            INFO(pad);
            CHECK(d->xpos[3 * p + 2] > 0.027);
        }
        CHECK(d->ncon >= 6);
    }
    mj_deleteData(d);
    mj_deleteModel(m);
}

TEST_CASE("URDF and MJCF exports are reproducible and refuse what is no assembly", "[robot][cli]") {
    const std::string dir = scratch_dir("converters/robot-cli");
    for (const char* name : {"a.xml", "b.xml", "a.urdf", "b.urdf"}) {
        const RunResult r =
            run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -q -o " + quote(dir + "/" + name));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
    }
    CHECK(slurp(dir + "/b.xml").find("meshdir=\"b\"") != std::string::npos);
    std::string a = slurp(dir + "/a.xml"), b = slurp(dir + "/b.xml");
    a.replace(a.find("meshdir=\"a\""), 11, "meshdir=\"b\"");
    CHECK(a == b);
    CHECK(slurp(dir + "/a/foot_pad.stl") == slurp(dir + "/b/foot_pad.stl"));

    // An NPSGDL2 model is no robot: a usage error, and nothing written.
    const RunResult gdl =
        run(quote(GDL2GLTF_EXE) + " models/aquarobot/foot_pad.gdl -o " + quote(dir + "/pad.urdf"));
    CHECK(gdl.exit_code == 1);
    CHECK(gdl.output.find("describes a robot: give one .assembly input") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/pad.urdf"));
    CHECK(!std::filesystem::exists(dir + "/pad"));

    // The mesh folder cannot be made (a file is in its place): exit 3, and
    // no model left behind.
    std::ofstream(dir + "/c") << "in the way";
    const RunResult blocked =
        run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(dir + "/c.urdf"));
    CHECK(blocked.exit_code == 3);
    CHECK(blocked.output.find("cannot create directory") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/c.urdf"));

    const RunResult help = run(quote(GDL2GLTF_EXE) + " --help");
    CHECK(help.output.find("robot.urdf") != std::string::npos);
    CHECK(help.output.find("MJCF") != std::string::npos);
}
