// Scene model -> OSG: nodes, their Geometries, lights and light models.
#include "gdl/viewer/scene_graph.hpp"

#include "gdl/scene_geometry.hpp"
#include "state_sets.hpp"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/MatrixTransform>

#include <algorithm>
#include <cstring>
#include <iostream>

namespace gdl::viewer {

int PrimitiveMap::primitive_of(std::uint32_t k) const {
    if (k >= count || runs_.empty()) return -1;
    auto it = std::upper_bound(runs_.begin(), runs_.end(), k,
                               [](std::uint32_t v, const Run& r) { return v < r.first; });
    return it == runs_.begin() ? -1 : int(std::prev(it)->primitive);
}

const PrimitiveMap* primitive_map(const osg::Drawable* d) {
    return d ? dynamic_cast<const PrimitiveMap*>(d->getUserData()) : nullptr;
}

ModelStats& ModelStats::operator+=(const ModelStats& o) {
    vertices += o.vertices;
    triangles += o.triangles;
    line_segments += o.line_segments;
    groups += o.groups;
    state_sets += o.state_sets;
    state_changes += o.state_changes;
    return *this;
}

osg::Matrixd to_osg(const Mat4d& m) { return osg::Matrixd(m.data()); }

namespace {

// Appends the triangles (or segments) of one primitive as GL_TRIANGLES (or
// GL_LINES) indices; returns how many it appended. Strips are expanded with
// their odd triangles turned back, so each keeps the strip's winding;
// triangles with a repeated vertex (zero area) are dropped, as the exporter
// drops them. Triangles come from the scene model's one decoder.
std::uint32_t append_primitive(const Node& n, const Primitive& p, std::vector<GLuint>& out) {
    const std::uint32_t* ix = n.indices.data() + p.first_index;
    const std::uint32_t c = p.index_count;
    std::uint32_t made = 0;
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
        if (a == b || b == d || a == d) return;
        out.insert(out.end(), {a, b, d});
        ++made;
    };
    switch (p.topology) {
    case Topology::TriangleStrip:
    case Topology::Triangles: for_each_triangle_index(n, p, tri); break;
    case Topology::LineStrip:
    case Topology::LineLoop:
        for (std::uint32_t i = 0; i + 1 < c; ++i, ++made) out.insert(out.end(), {ix[i], ix[i + 1]});
        if (p.topology == Topology::LineLoop && c > 2) {
            out.insert(out.end(), {ix[c - 1], ix[0]});
            ++made;
        }
        break;
    }
    return made;
}

bool is_lines(const Primitive& p) {
    return p.topology == Topology::LineStrip || p.topology == Topology::LineLoop;
}

template <class OsgArray, class Src>
osg::ref_ptr<OsgArray> copy_array(const std::vector<Src>& src) {
    // Eigen's fixed-size float vectors are packed like osg::Vec*f.
    static_assert(sizeof(Src) == sizeof(typename OsgArray::ElementDataType));
    osg::ref_ptr<OsgArray> a = new OsgArray(unsigned(src.size()));
    if (!src.empty())
        std::memcpy(static_cast<void*>(&(*a)[0]), src.data(), src.size() * sizeof(Src));
    return a;
}

class Builder {
public:
    Builder(std::shared_ptr<const Scene> scene, const BuildOptions& o)
        : scene_ptr_(std::move(scene)), s_(*scene_ptr_), o_(o), states_(s_, o_) {}

    SceneGraph run() {
        g_.root = new osg::Group;
        g_.root->setName(s_.files.empty() ? "gdl" : s_.files.front());
        g_.nodes.resize(s_.nodes.size());
        for (std::uint32_t r : s_.roots) g_.root->addChild(node(r));
        g_.stats.state_sets = states_.size();
        return std::move(g_);
    }

private:
    osg::Group* node(std::uint32_t index) {
        const Node& n = s_.nodes[index];
        osg::ref_ptr<osg::Group> group;
        if (!n.transform.isIdentity() || (o_.movable && o_.movable(s_, index)))
            group = new osg::MatrixTransform(to_osg(n.transform));
        else
            group = new osg::Group;
        group->setName(n.name);
        g_.nodes[index] = group;
        // An instance (an assembly's part on six legs) shares its
        // prototype's subgraph: OSG lets a node have many parents, so the
        // part is built and uploaded once.
        if (n.instance_of >= 0) {
            const auto proto = std::uint32_t(n.instance_of);
            group->addChild(g_.nodes[proto] ? g_.nodes[proto].get() : node(proto));
            return group.get();
        }
        if (!n.primitives.empty()) group->addChild(geode(index));
        lights(n, *group);
        for (std::uint32_t c : n.children) group->addChild(node(c));
        return group.get();
    }

    struct Bucket {
        DrawState key;
        std::vector<GLuint> indices;
        osg::ref_ptr<PrimitiveMap> map;
    };

    osg::Geode* geode(std::uint32_t index) {
        const Node& n = s_.nodes[index];
        g_.stats.vertices += n.positions.size();
        auto positions = copy_array<osg::Vec3Array>(n.positions);
        osg::ref_ptr<osg::Vec3Array> normals;
        if (n.normals.size() == n.positions.size()) normals = copy_array<osg::Vec3Array>(n.normals);
        osg::ref_ptr<osg::Vec2Array> texcoords;
        if (n.texcoords.size() == n.positions.size())
            texcoords = copy_array<osg::Vec2Array>(n.texcoords);
        osg::ref_ptr<osg::Vec4Array> colors;
        if (n.colors.size() == n.positions.size()) colors = copy_array<osg::Vec4Array>(n.colors);

        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->setName(n.name);
        for (const Group& grp : o_.merge_groups ? n.merged_groups() : n.faithful_groups()) {
            // A group splits further where drawing differs: decal layers,
            // vertex colours (lmcolor replaces diffuse), lines.
            std::vector<Bucket> buckets;
            for (std::uint32_t pi : grp.primitives) {
                const Primitive& p = n.primitives[pi];
                DrawState key;
                key.state = grp.state;
                key.decal_layer = p.decal_layer;
                key.colors = p.has_colors && colors;
                key.lines = is_lines(p);
                auto b = std::find_if(buckets.begin(), buckets.end(), [&](const Bucket& x) {
                    return x.key.decal_layer == key.decal_layer && x.key.colors == key.colors &&
                           x.key.lines == key.lines;
                });
                if (b == buckets.end()) {
                    buckets.push_back({key, {}, new PrimitiveMap(scene_ptr_, index, key.lines)});
                    b = std::prev(buckets.end());
                }
                b->map->runs().push_back({b->map->count, pi});
                b->map->count += append_primitive(n, p, b->indices);
            }
            for (Bucket& b : buckets)
                if (!b.indices.empty())
                    geode->addDrawable(geometry(n, b, positions, normals, texcoords, colors));
        }
        return geode.release();
    }

    osg::Geometry* geometry(const Node& n, Bucket& b, osg::Vec3Array* positions,
                            osg::Vec3Array* normals, osg::Vec2Array* texcoords,
                            osg::Vec4Array* colors) {
        if (b.key.colors)
            for (GLuint i : b.indices)
                if (n.colors[i].w() < 1.f) {
                    b.key.translucent_colors = true;
                    break;
                }
        osg::ref_ptr<osg::Geometry> geom = new osg::Geometry;
        geom->setUseDisplayList(false);  // VBOs: no multi-second list compile on 2M triangles
        geom->setUseVertexBufferObjects(true);
        geom->setVertexArray(positions);
        if (!b.key.lines && normals) geom->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
        if (texcoords && s_.states[b.key.state].textured())
            geom->setTexCoordArray(0, texcoords, osg::Array::BIND_PER_VERTEX);
        if (b.key.colors) {
            geom->setColorArray(colors, osg::Array::BIND_PER_VERTEX);
        } else if (b.key.lines) {
            osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1);
            (*c)[0] = states_.line_color(b.key.state);
            geom->setColorArray(c.get(), osg::Array::BIND_OVERALL);
        }
        const GLenum mode = b.key.lines ? GL_LINES : GL_TRIANGLES;
        geom->addPrimitiveSet(new osg::DrawElementsUInt(mode, b.indices.begin(), b.indices.end()));
        osg::StateSet* ss = states_.get(b.key);
        geom->setStateSet(ss);
        if (o_.pick_maps) geom->setUserData(b.map.get());
        (b.key.lines ? g_.stats.line_segments : g_.stats.triangles) += b.map->count;
        ++g_.stats.groups;
        if (ss != last_state_) ++g_.stats.state_changes;
        last_state_ = ss;
        return geom.release();
    }

    void lights(const Node& n, osg::Group& group) {
        osg::StateSet* ss = nullptr;
        if (n.light_model >= 0) {
            const LightModel& lm = s_.light_models[std::size_t(n.light_model)];
            osg::ref_ptr<osg::LightModel> m = new osg::LightModel;
            m->setAmbientIntensity({lm.ambient.x(), lm.ambient.y(), lm.ambient.z(), 1.f});
            m->setLocalViewer(lm.local_viewer);
            m->setTwoSided(lm.two_side);
            ss = group.getOrCreateStateSet();
            ss->setAttributeAndModes(m.get(), osg::StateAttribute::ON);
        }
        for (int li : n.lights) {
            if (next_light_ >= 8) {
                std::cerr << "gdl_viewer: warning: light '" << s_.lights[std::size_t(li)].name
                          << "' left off: OpenGL has 8 lights\n";
                continue;
            }
            const Light& l = s_.lights[std::size_t(li)];
            osg::ref_ptr<osg::Light> light = new osg::Light(next_light_++);
            light->setName(l.name);
            light->setPosition(osg::Vec4(float(l.position.x()), float(l.position.y()),
                                         float(l.position.z()), float(l.position.w())));
            const osg::Vec4 c(l.color.x(), l.color.y(), l.color.z(), 1.f);
            light->setDiffuse(c);
            light->setSpecular(c);
            light->setAmbient({0, 0, 0, 1});
            if (l.spot_direction)
                light->setDirection(osg::Vec3(float(l.spot_direction->x()),
                                              float(l.spot_direction->y()),
                                              float(l.spot_direction->z())));
            light->setSpotExponent(l.spot_exponent);
            light->setSpotCutoff(l.spot_spread);
            if (n.light_model >= 0) {
                const LightModel& lm = s_.light_models[std::size_t(n.light_model)];
                light->setConstantAttenuation(lm.attenuation_constant);
                light->setLinearAttenuation(lm.attenuation_linear);
            }
            osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
            source->setName(l.name);
            source->setLight(light.get());
            source->setStateSetModes(*g_.root->getOrCreateStateSet(), osg::StateAttribute::ON);
            group.addChild(source.get());
            g_.has_lights = true;
        }
    }

    std::shared_ptr<const Scene> scene_ptr_;
    const Scene& s_;
    const BuildOptions& o_;
    StateSets states_;
    SceneGraph g_;
    unsigned next_light_ = 0;
    osg::StateSet* last_state_ = nullptr;

public:
    void set_first_light(unsigned l) { next_light_ = l; }
};

}  // namespace

SceneGraph build_scene_graph(std::shared_ptr<const Scene> scene, const BuildOptions& options) {
    Builder b(std::move(scene), options);
    b.set_first_light(options.first_light);
    return b.run();
}

}  // namespace gdl::viewer
