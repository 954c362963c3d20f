// The live scene of an assembly: the part models loaded once as prototypes,
// a node per frame, instances and lod switches under the frames. See
// gdl/assembly_scene.hpp.
#include "gdl/assembly_scene.hpp"

#include <algorithm>
#include <string>

namespace gdl {
namespace {

std::uint32_t add_node(Scene& scene, int parent, std::string name, std::uint32_t file) {
    const auto index = std::uint32_t(scene.nodes.size());
    Node n;
    n.name = std::move(name);
    n.file = file;
    n.parent = parent;
    scene.nodes.push_back(std::move(n));
    if (parent >= 0) scene.nodes[std::size_t(parent)].children.push_back(index);
    return index;
}

// A part hung on six legs is six instances of one prototype: Performer let a
// geode have many parents, the scene model gives a node one and lets
// instances show another node's content.
std::uint32_t add_instance(Scene& scene, std::uint32_t parent, std::string name,
                           std::uint32_t prototype) {
    const std::uint32_t index = add_node(scene, int(parent), std::move(name), 0);
    Node& n = scene.nodes[index];
    n.instance_of = int(prototype);
    n.file = scene.nodes[prototype].file;
    return index;
}

}  // namespace

AssemblyScene AssemblyScene::load(const Assembly& a, const AssemblySceneOptions& options,
                                  Diagnostics* diagnostics) {
    AssemblyScene out;
    out.assembly_ = a;
    Session session(options.load);
    for (const std::string& lib : a.libraries) session.load(lib);
    out.part_node_.resize(a.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i)
        out.part_node_[i] = session.load(a.parts[i].path);
    if (diagnostics)
        for (const Diagnostic& d : session.diagnostics().all()) diagnostics->report(d);

    // The session's nodes stay as they are, out of the tree: the libraries'
    // roots unused, the parts' roots prototypes of the instances below.
    Scene& s = out.scene_;
    s = std::move(session.scene());
    s.roots.clear();
    const auto assembly_file = std::uint32_t(s.files.size());
    s.files.push_back(a.file);

    // A frame's children in the order a converter writes them: its parts,
    // its lods, then its child frames (parents precede children).
    out.frame_node_.resize(a.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        const AssemblyFrame& f = a.frames[i];
        const int parent = f.parent < 0 ? -1 : int(out.frame_node_[std::size_t(f.parent)]);
        const std::uint32_t node = add_node(s, parent, f.name, assembly_file);
        out.frame_node_[i] = node;
        if (parent < 0) s.roots.push_back(node);
        for (int p : f.parts)
            add_instance(s, node, f.name + ":" + a.parts[std::size_t(p)].name,
                         out.part_node_[std::size_t(p)]);
        for (int d : f.lods) {
            const AssemblyLod& lod = a.lods[std::size_t(d)];
            LodSwitch sw;
            sw.frame = int(i);
            sw.lod = d;
            sw.ranges = lod.ranges;
            sw.node = add_node(s, int(node), f.name + ":" + lod.name, assembly_file);
            s.nodes[sw.node].lod_ranges = lod.ranges;
            s.nodes[sw.node].fixed_level =
                options.lod_level < 0 ? -1 : std::min(options.lod_level, int(lod.parts.size()) - 1);
            for (int p : lod.parts)
                sw.levels.push_back(add_instance(s, sw.node,
                                                 f.name + ":" + a.parts[std::size_t(p)].name,
                                                 out.part_node_[std::size_t(p)]));
            out.lods_.push_back(std::move(sw));
        }
    }
    out.node_frame_.assign(s.nodes.size(), -1);
    for (std::size_t f = 0; f < a.frames.size(); ++f) out.node_frame_[out.frame_node_[f]] = int(f);
    out.world_.resize(a.frames.size());
    out.posture_ = rest_posture(a);
    // Static frames keep the transform set here; set_posture touches only
    // the joints and free frames.
    for (std::size_t f = 0; f < a.frames.size(); ++f)
        s.nodes[out.frame_node_[f]].transform = local_transform(a, out.posture_, int(f));
    out.set_posture(out.posture_);
    return out;
}

int AssemblyScene::node_of_frame(int frame) const {
    return int(frame_node_.at(std::size_t(frame)));
}

int AssemblyScene::frame_of_node(int node) const { return node_frame_.at(std::size_t(node)); }

int AssemblyScene::node_of_part(int part) const { return int(part_node_.at(std::size_t(part))); }

void AssemblyScene::set_posture(const Posture& p) {
    const std::size_t frames = assembly_.frames.size();
    if (p.angles.size() != frames || p.placements.size() != frames)
        throw Error("a posture of " + std::to_string(p.angles.size()) + " angles and " +
                    std::to_string(p.placements.size()) + " placements for assembly '" +
                    assembly_.name + "' of " + std::to_string(frames) + " frames");
    if (&p != &posture_) {
        // Element by element: the vectors keep their storage.
        std::copy(p.angles.begin(), p.angles.end(), posture_.angles.begin());
        std::copy(p.placements.begin(), p.placements.end(), posture_.placements.begin());
    }
    for (std::size_t f = 0; f < frames; ++f) {
        const AssemblyFrame& frame = assembly_.frames[f];
        Mat4d& local = scene_.nodes[frame_node_[f]].transform;
        if (frame.kind == FrameKind::Joint || frame.kind == FrameKind::Free)
            local = local_transform(assembly_, posture_, int(f));
        // Parents precede children: as world_transforms computes it.
        world_[f] = frame.parent < 0 ? local : Mat4d(world_[std::size_t(frame.parent)] * local);
    }
}

const Mat4d& AssemblyScene::world_transform(int frame) const {
    return world_.at(std::size_t(frame));
}

Scene build_scene(const Assembly& a, const Posture& posture, const AssemblySceneOptions& options,
                  Diagnostics* diagnostics) {
    AssemblyScene live = AssemblyScene::load(a, options, diagnostics);
    live.set_posture(posture);
    return live.scene();
}

}  // namespace gdl
