#include "gdl/viewer/picking.hpp"

#include "gdl/viewer/overlays.hpp"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/KdTree>
#include <osg/MatrixTransform>
#include <osg/PolygonMode>
#include <osg/PolygonOffset>
#include <osgUtil/LineSegmentIntersector>

#include <cstdio>
#include <sstream>

namespace gdl::viewer {
namespace {

const char* texenv_name(TexEnvMode m) {
    switch (m) {
    case TexEnvMode::Modulate: return "modulate";
    case TexEnvMode::Decal: return "decal";
    case TexEnvMode::Blend: return "blend";
    }
    return "?";
}

// The primitive's triangles, placed in the world, as an unlit overlay drawn
// over the model (filled translucent and outlined).
osg::ref_ptr<osg::Node> highlight(const osg::Geometry& geom, const PrimitiveMap& map, int primitive,
                                  const osg::Matrixd& world) {
    std::uint32_t first = 0, last = map.count;
    const auto& runs = map.runs();
    for (std::size_t i = 0; i < runs.size(); ++i)
        if (int(runs[i].primitive) == primitive) {
            first = runs[i].first;
            last = i + 1 < runs.size() ? runs[i + 1].first : map.count;
        }
    auto* v = dynamic_cast<const osg::Vec3Array*>(geom.getVertexArray());
    auto* e = dynamic_cast<const osg::DrawElementsUInt*>(geom.getPrimitiveSet(0));
    osg::ref_ptr<osg::Vec3Array> points = new osg::Vec3Array;
    const unsigned per = map.lines() ? 2 : 3;
    if (v && e)
        for (std::uint32_t k = first; k < last; ++k)
            for (unsigned j = 0; j < per; ++j) points->push_back((*v)[(*e)[k * per + j]]);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    for (int outline = 0; outline < 2; ++outline) {
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        g->setVertexArray(points.get());
        osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1);
        (*c)[0] = outline ? osg::Vec4(1.f, 0.1f, 0.6f, 1.f) : osg::Vec4(0.1f, 0.95f, 1.f, 0.6f);
        g->setColorArray(c.get(), osg::Array::BIND_OVERALL);
        g->addPrimitiveSet(
            new osg::DrawArrays(map.lines() ? GL_LINES : GL_TRIANGLES, 0, GLsizei(points->size())));
        osg::StateSet* ss = g->getOrCreateStateSet();
        if (outline)
            ss->setAttributeAndModes(
                new osg::PolygonMode(osg::PolygonMode::FRONT_AND_BACK, osg::PolygonMode::LINE));
        else
            ss->setMode(GL_BLEND, osg::StateAttribute::ON);
        geode->addDrawable(g.get());
    }
    osg::StateSet* ss = geode->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    ss->setTextureMode(0, GL_TEXTURE_2D, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    ss->setAttributeAndModes(new osg::PolygonOffset(-2.f, -8.f), osg::StateAttribute::ON);
    ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    // The drawable's own vertices under its world matrix, composed in
    // double: a model kilometres out is highlighted where it is drawn.
    osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform(world);
    placed->addChild(geode.get());
    placed->setNodeMask(kOverlayMask);
    return placed;
}

// osg::LOD chooses its child by getDistanceToViewPoint, which
// IntersectionVisitor leaves at 0: below the assembly's first range (1 cm)
// no level would be hit. Hit the level that is drawn instead.
class PickVisitor : public osgUtil::IntersectionVisitor {
public:
    using osgUtil::IntersectionVisitor::IntersectionVisitor;
    float getDistanceToViewPoint(const osg::Vec3& pos, bool with_lod_scale) const override {
        return getDistanceToEyePoint(pos, with_lod_scale);
    }
};

}  // namespace

std::string describe(const PrimitiveMap& map, int primitive) {
    const Scene& s = map.scene();
    const Node& n = s.nodes[map.node()];
    const Primitive& p = n.primitives[std::size_t(primitive)];
    const State& st = s.states[p.state];
    std::ostringstream out;
    out << (p.loc.file < s.files.size() ? s.files[p.loc.file] : std::string("?")) << ':'
        << p.loc.line << ':' << p.loc.column << ": " << to_string(p.kind) << " of "
        << p.source_vertices << " vertices";
    if (p.triangle_count()) out << ", " << p.triangle_count() << " triangles";
    out << ", node " << n.name << "; material ";
    if (st.material < 0) {
        out << "(default)";
    } else {
        const Material& m = s.materials[std::size_t(st.material)];
        if (m.from_setcolor) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "setcolor %.3g %.3g %.3g %.3g", m.diffuse.x(),
                          m.diffuse.y(), m.diffuse.z(), m.alpha);
            out << buf;
        } else {
            out << m.name;
        }
    }
    if (st.textured()) {
        const Texture& t = s.textures[std::size_t(st.texture)];
        const TexEnv& e = s.texenvs[std::size_t(st.texenv)];
        out << "; texture " << t.name << " (" << t.file << "), texenv " << e.name << " ("
            << texenv_name(e.mode) << ')';
    } else {
        out << "; untextured";
    }
    if (p.decal_set) out << "; decal set " << p.decal_set << " layer " << p.decal_layer;
    return out.str();
}

std::optional<Pick> pick(osgViewer::View& view, float x, float y) {
    osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
        new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, y);
    PickVisitor visit(ray.get());
    visit.setLODSelectionMode(osgUtil::IntersectionVisitor::USE_EYE_POINT_FOR_LOD_LEVEL_SELECTION);
    visit.setTraversalMask(~kOverlayMask);
    // The ray runs from the near plane to the far one. OSG draws with the
    // near and far it computes from the scene, but the camera keeps the
    // planes it was given: at 100 m, the bundled world's apron seen whole
    // lies beyond it and nothing was picked. The far plane reaches past the
    // scene while the ray is cast.
    osg::Camera* cam = view.getCamera();
    const osg::Matrixd projection = cam->getProjectionMatrix();
    double fovy = 0, aspect = 0, near = 0, far = 0;
    osg::Vec3d eye, centre, up;
    cam->getViewMatrixAsLookAt(eye, centre, up);
    const osg::BoundingSphere bound =
        view.getSceneData() ? view.getSceneData()->getBound() : osg::BoundingSphere();
    const double reach =
        bound.valid() ? (eye - osg::Vec3d(bound.center())).length() + bound.radius() : 0;
    if (cam->getProjectionMatrixAsPerspective(fovy, aspect, near, far) && reach * 1.01 > far)
        cam->setProjectionMatrixAsPerspective(fovy, aspect, near, reach * 1.01);
    cam->accept(visit);
    cam->setProjectionMatrix(projection);
    for (const auto& hit : ray->getIntersections()) {
        const PrimitiveMap* map = primitive_map(hit.drawable.get());
        const osg::Geometry* geom = hit.drawable ? hit.drawable->asGeometry() : nullptr;
        if (!map || !geom || map->lines()) continue;
        const int primitive = map->primitive_of(hit.primitiveIndex);
        if (primitive < 0) continue;
        Pick p;
        p.map = map;
        p.primitive = primitive;
        p.point = hit.getWorldIntersectPoint();
        p.description = describe(*map, primitive);
        p.highlight =
            highlight(*geom, *map, primitive, hit.matrix.valid() ? *hit.matrix : osg::Matrixd());
        return p;
    }
    return std::nullopt;
}

}  // namespace gdl::viewer
