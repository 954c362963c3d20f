// `cmake --install`, as a user installs: the tree it makes works on its own.
// The tree is moved after the install, and the programs are run from another
// directory, found on PATH: what they load and read (their modules, the
// bundled robot and world) must come from the moved tree, not from the build
// or the source tree this test runs beside.
#include "test_support.hpp"

#include "gdl/version.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

// The loader's account of the run (glibc's LD_DEBUG=libs), from the file
// LD_DEBUG_OUTPUT=PREFIX wrote as PREFIX.PID.
std::string loader_log(const std::string& dir, const std::string& prefix) {
    std::string log;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind(prefix + ".", 0) == 0) {
            log += read_file(e.path().string());
            fs::remove(e.path());
        }
    return log;
}

// A fresh directory outside the build tree (a program in the build tree takes
// the build's modules and the source tree's models), removed at the end.
struct TempDir {
    std::string path;
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "gdl-install-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

// The modules a run initialised, as the loader names them.
bool loaded(const std::string& log, const std::string& file) {
    return log.find("calling init: " + file + "\n") != std::string::npos;
}

}  // namespace

TEST_CASE("cmake --install: the programs find their modules and the models in the moved tree",
          "[install][cli]") {
    const TempDir temp;
    const std::string dir = temp.path;
    const std::string staged = dir + "/staged";
    {
        const RunResult install = run(quote(CMAKE_EXE) + " --install " + quote(GDL_BINARY_DIR) +
                                      " --prefix " + quote(staged));
        INFO(install.output);
        REQUIRE(install.exit_code == 0);
    }
    const std::string root = dir + "/moved";
    fs::rename(staged, root);

    const std::string bin = root + "/" + GDL_INSTALL_BINDIR;
    const std::string modules = root + "/" + GDL_INSTALL_MODULE_SUBDIR;
    const std::string models = root + "/" + GDL_INSTALL_DATA_SUBDIR + "/models";
    for (const char* program : {"gdlinfo", "gdlfmt", "gdl2gltf", "gdl_terrain_gen"})
        CHECK(fs::is_regular_file(bin + "/" + program));
    REQUIRE(fs::is_regular_file(models + "/aquarobot/aquarobot.assembly"));
    REQUIRE(fs::is_regular_file(models + "/terrain/world.gdl"));
    REQUIRE(fs::is_regular_file(models + "/textures/sand.rgb"));

    const std::string work = dir + "/work";
    fs::create_directories(work);
    const std::string on_path = "PATH=" + quote(bin) + ":\"$PATH\" ";
    const std::string libraries = " --library " + quote(models + "/aquarobot/materials.gdl") +
                                  " --library " + quote(models + "/aquarobot/textures.gdl");
    const std::string world = quote(models + "/terrain/world.gdl");
    // The loader's account of a run, read back with loader_log(work, "ld").
    const std::string traced = "LD_DEBUG=libs LD_DEBUG_OUTPUT=" + quote(work + "/ld") + " ";

    {  // gdl2gltf: the textures through the installed image module, the same bytes
        const RunResult r = run_in(
            work, on_path + traced + "gdl2gltf " + world + libraries + " -o installed/world.glb");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const std::string log = loader_log(work, "ld");
        CHECK(loaded(log, modules + "/libgdl_osg_images.so"));
        CHECK(log.find(GDL_BINARY_DIR) == std::string::npos);
        // The build's program, on the same (installed) files: the same glTF
        // (the scene is named after the output file).
        const RunResult built =
            run_in(work, quote(GDL2GLTF_EXE) + " " + world + libraries + " -o built/world.glb");
        INFO(built.output);
        REQUIRE(built.exit_code == 0);
        CHECK(read_file(work + "/installed/world.glb") == read_file(work + "/built/world.glb"));
    }

    {  // gdl2gltf: assimp's formats through the installed writer module
        const RunResult r =
            run_in(work, on_path + traced + "gdl2gltf " + world + libraries + " -o world.ply");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        CHECK(fs::file_size(work + "/world.ply") > 0);
        CHECK(loaded(loader_log(work, "ld"), modules + "/libgdl_assimp_writer.so"));
    }

    for (const char* program : {"gdlinfo", "gdl2gltf"}) {  // the installed programs' version
        const RunResult r = run_in(work, on_path + program + " --version");
        CHECK(r.output == std::string(program) + " " + gdl::version() + "\n");
    }

    {  // gdlinfo reads the installed robot
        const RunResult r =
            run_in(work, on_path + "gdlinfo " + quote(models + "/aquarobot/aquarobot.assembly"));
        INFO(r.output);
        CHECK(r.exit_code == 0);
    }

    if (GDL_HAS_AQUASIM) {  // aquasim walks the installed robot on the installed world by default
        CHECK(fs::is_regular_file(bin + "/aquasim"));
        CHECK(run_in(work, on_path + "aquasim --version").output ==
              std::string("aquasim ") + gdl::version() + "\n");
        const RunResult r =
            run_in(work, on_path + "aquasim --headless --duration 1 -q --summary s.json");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const std::string summary = read_file(work + "/s.json");
        // settings.terrain: the world it walked on.
        CHECK_THAT(summary, Catch::Contains("\"" + models + "/terrain/world.gdl\""));
        CHECK_THAT(summary, Catch::Contains("\"distance_cm\""));
    }

    const std::string plugins = root + "/" + GDL_INSTALL_LIBDIR + "/" + GDL_OSG_PLUGIN_DIR;
    if (fs::is_regular_file(plugins + "/osgdb_gdl.so") && GDL_HAS_OSGCONV) {
        // OSG's own osgconv through the installed plugin, which decodes the
        // textures with the module installed beside it; the robot through the
        // plugin's second name, osgdb_assembly.so.
        const std::string osg = "OSG_LIBRARY_PATH=" + quote(root + "/" + GDL_INSTALL_LIBDIR) + " ";
        const RunResult r =
            run_in(work, osg + traced + "osgconv -O " +
                             quote("library=" + models + "/aquarobot/materials.gdl;" + models +
                                   "/aquarobot/textures.gdl") +
                             " " + world + " world.osgt");
        INFO(r.output);
        CHECK(r.exit_code == 0);
        CHECK(fs::is_regular_file(work + "/world.osgt"));
        const std::string log = loader_log(work, "ld");
        CHECK(loaded(log, plugins + "/osgdb_gdl.so"));
        CHECK(loaded(log, plugins + "/libgdl_osg_images.so"));
        const RunResult robot =
            run_in(work, osg + "osgconv " + quote(models + "/aquarobot/aquarobot.assembly") +
                             " robot.osgt");
        INFO(robot.output);
        CHECK(robot.exit_code == 0);
        CHECK(fs::is_regular_file(work + "/robot.osgt"));
    }

    if (GDL_PYTHON_TRIED) {  // import aquasim from the installed tree
        std::string site;
        for (const auto& e : fs::recursive_directory_iterator(root))
            if (e.path().filename().string().rfind("aquasim.cpython-", 0) == 0)
                site = e.path().parent_path().string();
        REQUIRE_FALSE(site.empty());
        const RunResult r =
            run_in(work, "PYTHONPATH=" + quote(site) +
                             " python3 -c 'import aquasim; print(aquasim.__file__)'");
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        CHECK(first_line(r.output).rfind(site + "/aquasim.cpython-", 0) == 0);
    }
}
