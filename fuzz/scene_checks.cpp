#include "scene_checks.hpp"

#include "gdl/info.hpp"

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

namespace {
template <typename Vec>
bool in_range(int i, const Vec& v) {
    return i >= -1 && (i < 0 || std::size_t(i) < v.size());
}
}  // namespace

void check_scene(const Scene& scene) {
    for (const State& st : scene.states) {
        require(in_range(st.material, scene.materials), "state material in range");
        require(in_range(st.texture, scene.textures), "state texture in range");
        require(in_range(st.texenv, scene.texenvs), "state texenv in range");
    }
    for (std::uint32_t r : scene.roots) {
        require(r < scene.nodes.size(), "root in range");
        require(scene.nodes[r].parent < 0, "a root has no parent");
    }
    for (std::size_t k = 0; k < scene.nodes.size(); ++k) {
        const Node& n = scene.nodes[k];
        const std::size_t nv = n.positions.size();
        require(n.normals.size() == nv, "one normal per position");
        require(n.texcoords.empty() || n.texcoords.size() == nv, "texcoords empty or per position");
        require(n.colors.empty() || n.colors.size() == nv, "colors empty or per position");
        require(n.file < scene.files.size(), "node file in range");
        for (std::uint32_t i : n.indices) require(i < nv, "index below the vertex count");
        for (std::uint32_t c : n.children) {
            require(c < scene.nodes.size(), "child in range");
            require(scene.nodes[c].parent == int(k), "child's parent is the node");
        }
        require(n.parent < int(scene.nodes.size()), "parent in range");
        for (int l : n.lights) require(l >= 0 && std::size_t(l) < scene.lights.size(), "light in range");
        require(in_range(n.light_model, scene.light_models), "light model in range");
        for (const Primitive& p : n.primitives) {
            require(std::size_t(p.first_index) + p.index_count <= n.indices.size(),
                    "primitive inside the node's indices");
            require(p.state < scene.states.size(), "primitive state in range");
            require(p.loc.file < scene.files.size(), "primitive file in range");
            require(p.loc.line >= 1 && p.loc.column >= 1, "primitive has a source position");
            if (p.topology == Topology::Triangles)
                require(p.index_count % 3 == 0, "a triangle list holds whole triangles");
            if (p.has_texcoords) require(!n.texcoords.empty(), "textured primitive has texcoords");
            if (p.has_colors) require(!n.colors.empty(), "coloured primitive has colors");
            (void)p.triangle_count();
        }
        std::size_t grouped = 0;
        for (const Group& g : n.faithful_groups()) {
            for (std::uint32_t i : g.primitives) require(i < n.primitives.size(), "group member in range");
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
        fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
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
