#include "gdl/viewer/overlays.hpp"

#include <osg/ComputeBoundsVisitor>
#include <osg/Geometry>
#include <osg/NodeVisitor>

#include <algorithm>
#include <set>

namespace gdl::viewer {
namespace {

osg::ref_ptr<osg::Geode> line_geode(osg::Vec3Array* points, const osg::Vec4& color) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    g->setVertexArray(points);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1);
    (*c)[0] = color;
    g->setColorArray(c.get(), osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, GLsizei(points->size())));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g.get());
    geode->getOrCreateStateSet()->setMode(
        GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    geode->getOrCreateStateSet()->setTextureMode(
        0, GL_TEXTURE_2D, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    geode->setNodeMask(kOverlayMask);
    return geode;
}

// Visits every Geode with its world matrix (overlays are built once, in the
// pose the model has when asked for).
class GeodeWalker : public osg::NodeVisitor {
public:
    GeodeWalker() : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN) {}
    void apply(osg::Geode& g) override {
        if (g.getNodeMask() & kOverlayMask) return;
        visit(g, osg::computeLocalToWorld(getNodePath()));
    }
    virtual void visit(osg::Geode&, const osg::Matrixd& world) = 0;
};

class NormalLines : public GeodeWalker {
public:
    explicit NormalLines(float length) : length_(length), out(new osg::Vec3Array) {}
    void visit(osg::Geode& g, const osg::Matrixd& world) override {
        for (unsigned i = 0; i < g.getNumDrawables(); ++i) {
            auto* geom = g.getDrawable(i)->asGeometry();
            if (!geom) continue;
            auto* v = dynamic_cast<osg::Vec3Array*>(geom->getVertexArray());
            auto* n = dynamic_cast<osg::Vec3Array*>(geom->getNormalArray());
            if (!v || !n || n->size() != v->size()) continue;
            // The builder shares a node's arrays between its Geometries: draw
            // each array's normals once.
            if (!seen_.insert(v).second) continue;
            for (std::size_t k = 0; k < v->size(); ++k) {
                const osg::Vec3 p = (*v)[k] * world;
                osg::Vec3 d = osg::Matrixd::transform3x3((*n)[k], world);
                d.normalize();
                out->push_back(p);
                out->push_back(p + d * length_);
            }
        }
    }
    float length_;
    osg::ref_ptr<osg::Vec3Array> out;
    std::set<const void*> seen_;
};

class BoxLines : public GeodeWalker {
public:
    BoxLines() : out(new osg::Vec3Array) {}
    void visit(osg::Geode& g, const osg::Matrixd& world) override {
        osg::BoundingBox box;
        for (unsigned i = 0; i < g.getNumDrawables(); ++i)
            box.expandBy(g.getDrawable(i)->getBoundingBox());
        if (!box.valid()) return;
        static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
        for (const auto& e : edges) {
            out->push_back(box.corner(unsigned(e[0])) * world);
            out->push_back(box.corner(unsigned(e[1])) * world);
        }
    }
    osg::ref_ptr<osg::Vec3Array> out;
};

}  // namespace

osg::ref_ptr<osg::Node> make_normals(osg::Node* model, float length) {
    NormalLines walk(length);
    model->accept(walk);
    return line_geode(walk.out.get(), {0.2f, 0.9f, 1.f, 1.f});
}

osg::ref_ptr<osg::Node> make_bounding_boxes(osg::Node* model) {
    BoxLines walk;
    model->accept(walk);
    return line_geode(walk.out.get(), {1.f, 0.85f, 0.1f, 1.f});
}

osg::ref_ptr<osg::Fog> make_fog(const osg::BoundingSphere& bound, double distance,
                                const osg::Vec4& color) {
    osg::ref_ptr<osg::Fog> fog = new osg::Fog;
    fog->setMode(osg::Fog::LINEAR);
    fog->setColor(color);
    fog->setStart(float(std::max(0.0, distance - bound.radius())));
    fog->setEnd(float(distance + 0.25 * bound.radius()));
    return fog;
}

namespace {
osg::ref_ptr<osgText::Text> text_block(osgText::Text::AlignmentType align) {
    // The HUD is drawn 1:1 on screen, where neither anisotropic filtering
    // nor mipmaps buy anything; osgText's defaults (16x anisotropy,
    // trilinear) make each of the outline shader's ten glyph samples a
    // many-tap one, and under llvmpipe the two status lines alone cost
    // 45 ms a frame (aquasim's window drew 14 frames/s for it). Set before
    // the first glyph is made: the glyph textures take them then.
    osgText::Font::getDefaultFont()->setMaxAnisotropy(1.f);
    osgText::Font::getDefaultFont()->setMinFilterHint(osg::Texture::LINEAR);
    osg::ref_ptr<osgText::Text> t = new osgText::Text;
    t->setCharacterSize(16.f);
    t->setColor({1.f, 1.f, 1.f, 1.f});
    t->setBackdropType(osgText::Text::OUTLINE);
    t->setBackdropColor({0.f, 0.f, 0.f, 1.f});
    t->setAlignment(align);
    t->setDataVariance(osg::Object::DYNAMIC);
    return t;
}
}  // namespace

Hud::Hud(int width, int height)
    : camera_(new osg::Camera),
      top_left_(text_block(osgText::Text::LEFT_TOP)),
      center_(text_block(osgText::Text::CENTER_CENTER)),
      bottom_left_(text_block(osgText::Text::LEFT_BOTTOM)) {
    camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera_->setClearMask(GL_DEPTH_BUFFER_BIT);
    camera_->setRenderOrder(osg::Camera::POST_RENDER);
    camera_->setAllowEventFocus(false);
    camera_->setViewMatrix(osg::Matrix::identity());
    camera_->setNodeMask(kOverlayMask);
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(top_left_.get());
    g->addDrawable(center_.get());
    g->addDrawable(bottom_left_.get());
    osg::StateSet* ss = g->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    ss->setMode(GL_FOG, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    camera_->addChild(g.get());
    resize(width, height);
}

void Hud::resize(int width, int height) {
    camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
    top_left_->setPosition({10.f, float(height) - 10.f, 0.f});
    center_->setPosition({float(width) / 2, float(height) / 2, 0.f});
    bottom_left_->setPosition({10.f, 10.f, 0.f});
}

}  // namespace gdl::viewer
