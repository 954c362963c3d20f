// Builds one gdl::Scene of an assembly: a node per frame carrying its
// transform, the parts' geometry copied under the frames that hang them.
#include "gdl/assembly.hpp"

#include <algorithm>

namespace gdl {
namespace {

// Copies node `src_index` of `src` (and the units it loaded) into `out` as a
// child of `parent`. A part hung on six legs becomes six copies: the scene
// model gives each node one parent, where Performer let a geode have many.
std::uint32_t copy_subtree(const Scene& src, std::uint32_t src_index, Scene& out,
                           std::uint32_t parent, std::string name) {
    auto index = std::uint32_t(out.nodes.size());
    out.nodes.push_back(src.nodes[src_index]);
    Node& n = out.nodes.back();
    if (!name.empty()) n.name = std::move(name);
    n.parent = int(parent);
    n.children.clear();
    out.nodes[parent].children.push_back(index);
    for (std::uint32_t c : src.nodes[src_index].children) copy_subtree(src, c, out, index, {});
    return index;
}

std::uint32_t add_group(Scene& out, std::uint32_t parent, std::string name, std::uint32_t file) {
    auto index = std::uint32_t(out.nodes.size());
    Node n;
    n.name = std::move(name);
    n.file = file;
    n.parent = int(parent);
    out.nodes.push_back(std::move(n));
    out.nodes[parent].children.push_back(index);
    return index;
}

}  // namespace

Scene build_scene(const Assembly& a, const Posture& posture, const AssemblySceneOptions& options,
                  Diagnostics* diagnostics) {
    Session session(options.load);
    for (const std::string& lib : a.libraries) session.load(lib);
    std::vector<std::uint32_t> part_node(a.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) part_node[i] = session.load(a.parts[i].path);
    if (diagnostics)
        for (const Diagnostic& d : session.diagnostics().all()) diagnostics->report(d);

    const Scene& src = session.scene();
    Scene out;
    out.files = src.files;
    out.materials = src.materials;
    out.textures = src.textures;
    out.texenvs = src.texenvs;
    out.lights = src.lights;
    out.light_models = src.light_models;
    out.states = src.states;
    auto assembly_file = std::uint32_t(out.files.size());
    out.files.push_back(a.file);

    std::vector<std::uint32_t> frame_node(a.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        const AssemblyFrame& f = a.frames[i];
        auto index = std::uint32_t(out.nodes.size());
        if (f.parent < 0) {
            Node n;
            n.name = f.name;
            n.file = assembly_file;
            out.nodes.push_back(std::move(n));
            out.roots.push_back(index);
        } else {
            add_group(out, frame_node[std::size_t(f.parent)], f.name, assembly_file);
        }
        out.nodes[index].transform = local_transform(a, posture, int(i));
        frame_node[i] = index;

        for (int p : f.parts)
            copy_subtree(src, part_node[std::size_t(p)], out, index, f.name + ":" + a.parts[std::size_t(p)].name);
        for (int d : f.lods) {
            const AssemblyLod& lod = a.lods[std::size_t(d)];
            if (options.lod_level < 0) {
                std::uint32_t g = add_group(out, index, f.name + ":" + lod.name, assembly_file);
                for (int p : lod.parts)
                    copy_subtree(src, part_node[std::size_t(p)], out, g, f.name + ":" + a.parts[std::size_t(p)].name);
            } else {
                int level = std::min(options.lod_level, int(lod.parts.size()) - 1);
                int p = lod.parts[std::size_t(level)];
                copy_subtree(src, part_node[std::size_t(p)], out, index, f.name + ":" + a.parts[std::size_t(p)].name);
            }
        }
    }
    return out;
}

}  // namespace gdl
