#include "world_scene.hpp"

namespace gdl {
namespace {

template <typename T>
std::uint32_t append_all(std::vector<T>& into, const std::vector<T>& from) {
    const auto base = std::uint32_t(into.size());
    into.insert(into.end(), from.begin(), from.end());
    return base;
}

int shifted(int index, std::uint32_t base) { return index < 0 ? index : index + int(base); }

}  // namespace

void append_scene(Scene& into, const Scene& from) {
    const std::uint32_t files = append_all(into.files, from.files);
    const std::uint32_t materials = append_all(into.materials, from.materials);
    const std::uint32_t textures = append_all(into.textures, from.textures);
    const std::uint32_t texenvs = append_all(into.texenvs, from.texenvs);
    const std::uint32_t lights = append_all(into.lights, from.lights);
    const std::uint32_t light_models = append_all(into.light_models, from.light_models);
    const std::uint32_t states = append_all(into.states, from.states);
    const std::uint32_t nodes = append_all(into.nodes, from.nodes);
    for (std::size_t i = states; i < into.states.size(); ++i) {
        State& s = into.states[i];
        s.material = shifted(s.material, materials);
        s.texture = shifted(s.texture, textures);
        s.texenv = shifted(s.texenv, texenvs);
    }
    for (std::size_t i = materials; i < into.materials.size(); ++i)
        into.materials[i].defined_at.file += files;
    for (std::size_t i = textures; i < into.textures.size(); ++i)
        into.textures[i].defined_at.file += files;
    for (std::size_t i = texenvs; i < into.texenvs.size(); ++i)
        into.texenvs[i].defined_at.file += files;
    for (std::size_t i = lights; i < into.lights.size(); ++i)
        into.lights[i].defined_at.file += files;
    for (std::size_t i = light_models; i < into.light_models.size(); ++i)
        into.light_models[i].defined_at.file += files;
    for (std::size_t i = nodes; i < into.nodes.size(); ++i) {
        Node& n = into.nodes[i];
        n.file += files;
        n.parent = shifted(n.parent, nodes);
        n.light_model = shifted(n.light_model, light_models);
        for (int& l : n.lights) l = shifted(l, lights);
        for (std::uint32_t& c : n.children) c += nodes;
        for (Primitive& p : n.primitives) {
            p.state += states;
            p.loc.file += files;
        }
    }
    for (std::uint32_t r : from.roots) into.roots.push_back(r + nodes);
}

Scene surface_scene(const TriangleSurface& surface) {
    if (surface.indices.size() % 3 != 0)
        throw Error("world surface '" + surface.name + "': " +
                    std::to_string(surface.indices.size()) + " indices, not a multiple of 3");
    for (std::uint32_t i : surface.indices)
        if (i >= surface.vertices.size())
            throw Error("world surface '" + surface.name + "': index " + std::to_string(i) +
                        " out of range (" + std::to_string(surface.vertices.size()) + " vertices)");
    Scene scene;
    scene.files.push_back(surface.name);
    Material m;
    if (surface.kind == SurfaceKind::Water) {
        // The bundled worlds' `water` (models/aquarobot/materials.gdl).
        m.name = "water";
        m.diffuse = {0.25f, 0.5f, 0.65f};
        m.alpha = 0.55f;
    } else {
        m.name = "terrain";
        m.diffuse = {0.55f, 0.5f, 0.4f};
    }
    m.ambient = m.diffuse;
    scene.materials.push_back(m);
    State s;
    s.material = 0;
    scene.states.push_back(s);
    Node n;
    n.name = surface.name;
    n.transform.topRightCorner<3, 1>() = surface.origin;  // a glTF node's translation, in double
    n.positions = surface.vertices;
    n.indices = surface.indices;
    if (!n.indices.empty()) {
        Primitive p;
        p.topology = Topology::Triangles;
        p.index_count = std::uint32_t(n.indices.size());
        p.source_vertices = p.index_count;
        p.flat = true;  // triangles are planar: their facet normals are exact
        n.primitives.push_back(p);
    }
    scene.nodes.push_back(std::move(n));
    scene.roots.push_back(0);
    return scene;
}

}  // namespace gdl
