#include "scene_checks.hpp"

#include "gdl/info.hpp"
#include "gdl/scene_geometry.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace gdl::fuzz {

void require(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}

void check_scene(const Scene& scene) {
    for (const std::string& broken : validate(scene)) require(false, broken.c_str());
    for (const Node& n : scene.nodes) {
        for (const Primitive& p : n.primitives) (void)p.triangle_count();
        std::size_t grouped = 0;
        for (const Group& g : n.faithful_groups()) {
            for (std::uint32_t i : g.primitives)
                require(i < n.primitives.size(), "group member in range");
            grouped += g.primitives.size();
        }
        require(grouped == n.primitives.size(), "faithful groups hold every primitive once");
        grouped = 0;
        for (const Group& g : n.merged_groups()) grouped += g.primitives.size();
        require(grouped == n.primitives.size(), "merged groups hold every primitive once");
    }
    (void)scene.bounding_box();
    const SceneInfo info = summarize(scene);
    (void)to_text(info, {});
    (void)to_json(info, {});
}

void check_diagnostic(const Diagnostic& d, std::string_view text, const std::string& name) {
    require(!d.message.empty(), "a diagnostic has a message");
    require(!format(d).empty(), "a diagnostic formats");
    if (d.file != name) return;  // about a fixture the input included
    std::size_t lines = 1;
    for (char c : text) lines += c == '\n';
    require(d.line >= 1 && d.line <= lines, "diagnostic line inside the text");
    require(d.column >= 1 && d.column <= text.size() + 1, "diagnostic column inside the text");
    require(d.caret >= 1 && d.caret <= d.source_line.size() + 1, "caret inside the quoted line");
    require(d.source_line.size() <= 200, "a long line is quoted as a window");
}

std::string fixtures_dir() {
    if (const char* env = std::getenv("GDL_FUZZ_FIXTURES")) return env;
    return GDL_FUZZ_FIXTURES_DIR;
}

const std::string& scratch_dir() {
    static const std::string dir = [] {
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::path base =
            fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        fs::path d = base / ("gdl-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        static const std::string keep = d.string();
        std::atexit([] {
            std::error_code e;
            std::filesystem::remove_all(keep, e);
        });
        return d.string();
    }();
    return dir;
}

}  // namespace gdl::fuzz
