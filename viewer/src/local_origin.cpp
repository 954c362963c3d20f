#include "gdl/viewer/local_origin.hpp"

#include "gdl/scene_geometry.hpp"

#include <osg/Array>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/KdTree>
#include <osg/MatrixTransform>
#include <osg/NodeVisitor>
#include <osg/TexGen>

#include <vector>

namespace gdl::viewer {
namespace {

bool object_linear(const osg::StateSet* ss) {
    if (!ss) return false;
    for (unsigned u = 0; u < ss->getTextureAttributeList().size(); ++u)
        if (const auto* tg = dynamic_cast<const osg::TexGen*>(
                ss->getTextureAttribute(u, osg::StateAttribute::TEXGEN)))
            if (tg->getMode() == osg::TexGen::OBJECT_LINEAR) return true;
    return false;
}

// The state with its object-linear planes evaluated at v + offset, for
// vertices v moved by -offset.
osg::ref_ptr<osg::StateSet> moved_state(const osg::StateSet* ss, const osg::Vec3d& offset) {
    if (!object_linear(ss)) return const_cast<osg::StateSet*>(ss);
    osg::ref_ptr<osg::StateSet> copy = new osg::StateSet(*ss, osg::CopyOp::SHALLOW_COPY);
    for (unsigned u = 0; u < copy->getTextureAttributeList().size(); ++u) {
        const auto* tg = dynamic_cast<const osg::TexGen*>(
            copy->getTextureAttribute(u, osg::StateAttribute::TEXGEN));
        if (!tg || tg->getMode() != osg::TexGen::OBJECT_LINEAR) continue;
        osg::ref_ptr<osg::TexGen> moved = new osg::TexGen(*tg);
        for (auto c : {osg::TexGen::S, osg::TexGen::T, osg::TexGen::R, osg::TexGen::Q}) {
            osg::Plane p = tg->getPlane(c);
            p[3] += p[0] * offset.x() + p[1] * offset.y() + p[2] * offset.z();
            moved->setPlane(c, p);
        }
        const osg::StateSet::AttributeList& list = copy->getTextureAttributeList()[u];
        const auto it = list.find({osg::StateAttribute::TEXGEN, 0});
        const osg::StateAttribute::OverrideValue flags = it->second.second;
        copy->setTextureAttribute(u, moved.get(), flags);
    }
    return copy;
}

class Collect : public osg::NodeVisitor {
public:
    Collect() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    struct Found {
        osg::ref_ptr<osg::Node> node;  // a Geode, or a drawable outside one
        bool inherits_object_linear;
    };
    std::vector<Found> found;

    void apply(osg::Node& node) override {
        const bool pushed = object_linear(node.getStateSet());
        depth_ += pushed;
        traverse(node);
        depth_ -= pushed;
    }
    void apply(osg::Geode& geode) override { found.push_back({&geode, depth_ > 0}); }
    void apply(osg::Drawable& d) override {
        // Inside a Geode the geode is moved whole; elsewhere (OSG 3.6 lets
        // a drawable hang from a group) the drawable alone.
        for (unsigned i = 0; i < d.getNumParents(); ++i)
            if (d.getParent(i)->asGeode()) return;
        found.push_back({&d, depth_ > 0});
    }

private:
    int depth_ = 0;
};

osg::BoundingBox vertex_box(const osg::Geometry& g) {
    osg::BoundingBox b;
    if (const auto* v = dynamic_cast<const osg::Vec3Array*>(g.getVertexArray()))
        for (const osg::Vec3& p : *v) b.expandBy(p);
    return b;
}

void move_vertices(osg::Geometry& g, const osg::Vec3d& offset) {
    auto* v = dynamic_cast<osg::Vec3Array*>(g.getVertexArray());
    if (!v) return;
    for (osg::Vec3& p : *v)
        p = osg::Vec3(float(double(p.x()) - offset.x()), float(double(p.y()) - offset.y()),
                      float(double(p.z()) - offset.z()));
    v->dirty();
    g.dirtyBound();
    g.dirtyGLObjects();
    // A KdTree built at load (OSG_BUILD_KDTREES) holds the old vertices:
    // the picker builds a new one when it first needs it.
    if (dynamic_cast<const osg::KdTree*>(g.getShape())) g.setShape(nullptr);
}

std::vector<osg::Geometry*> geometries_of(osg::Node& n) {
    std::vector<osg::Geometry*> out;
    if (osg::Geode* geode = n.asGeode()) {
        for (unsigned i = 0; i < geode->getNumDrawables(); ++i)
            if (osg::Geometry* g = geode->getDrawable(i)->asGeometry()) out.push_back(g);
    } else if (osg::Geometry* g = n.asGeometry()) {
        out.push_back(g);
    }
    return out;
}

}  // namespace

std::size_t recentre_far_geometry(osg::Node& root, double grid) {
    Collect collect;
    root.accept(collect);
    std::size_t moved = 0;
    for (const Collect::Found& f : collect.found) {
        osg::Node& node = *f.node;
        const std::vector<osg::Geometry*> geoms = geometries_of(node);
        osg::BoundingBox box;
        bool shared = node.getNumParents() == 0;
        for (osg::Geometry* g : geoms) {
            box.expandBy(vertex_box(*g));
            // A geometry (or its vertices) drawn elsewhere too stays put.
            const osg::Array* v = g->getVertexArray();
            shared =
                shared || (g != &node && g->getNumParents() != 1) || (v && v->referenceCount() > 1);
        }
        if (!box.valid() || shared || f.inherits_object_linear) continue;
        const osg::Vec3 c = box.center();
        const Vec3d at = grid_point(Vec3d(c.x(), c.y(), c.z()), grid);  // gdl/scene_geometry.hpp
        const osg::Vec3d offset(at.x(), at.y(), at.z());
        if (offset == osg::Vec3d()) continue;
        for (osg::Geometry* g : geoms) {
            move_vertices(*g, offset);
            if (g != &node && g->getStateSet())
                g->setStateSet(moved_state(g->getStateSet(), offset).get());
        }
        if (node.getStateSet()) node.setStateSet(moved_state(node.getStateSet(), offset).get());
        osg::ref_ptr<osg::MatrixTransform> back =
            new osg::MatrixTransform(osg::Matrixd::translate(offset));
        back->setName(node.getName());
        osg::ref_ptr<osg::Node> keep = &node;
        // Every parent draws the node through the transform instead.
        while (node.getNumParents() > 0) {
            osg::Group* parent = node.getParent(0);
            parent->replaceChild(&node, back.get());
        }
        back->addChild(&node);
        ++moved;
    }
    return moved;
}

}  // namespace gdl::viewer
