#include "gdl/viewer/overlays.hpp"

#include <osg/ComputeBoundsVisitor>
#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osgText/Font>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <utility>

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
    // Overlays carry kOverlayMask alone; a model's nodes keep OSG's default
    // mask (all bits), so "mask & kOverlayMask" would skip the model too.
    GeodeWalker() : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN) { setTraversalMask(~kOverlayMask); }
    void apply(osg::Geode& g) override { visit(g, osg::computeLocalToWorld(getNodePath())); }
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

void FrameRate::tick(double seconds) {
    if (last_ >= 0 && seconds > last_)
        fps_ = fps_ <= 0 ? 1 / (seconds - last_) : 0.9 * fps_ + 0.1 / (seconds - last_);
    last_ = seconds;
}

std::string statistics_text(double frames_per_second, const ModelStats& stats) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%.1f frames/s\nvertices %llu\ntriangles %llu\nline segments %llu\n"
                  "groups %llu\nstate sets %llu\nstate changes %llu",
                  frames_per_second, (unsigned long long)stats.vertices,
                  (unsigned long long)stats.triangles, (unsigned long long)stats.line_segments,
                  (unsigned long long)stats.groups, (unsigned long long)stats.state_sets,
                  (unsigned long long)stats.state_changes);
    return buf;
}

namespace {

// The HUD's face: a TrueType monospace (columns of figures stay put as they
// change) from Debian's fonts-dejavu-core, through OSG's freetype plugin.
// OSG's built-in font is an 8x12 bitmap: drawn at 16 pixels it is magnified
// 1.33x, and bilinear filtering merges its one-texel strokes ("." became a
// blot, "o" read as "c"). The path is fixed, not a fontconfig match, so
// that the pictures do not depend on which fonts a machine has.
constexpr const char* kHudFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
constexpr float kTrueTypeSize = 16.f;
constexpr float kBuiltInSize = 12.f;  // the built-in font's own height: drawn 1:1

// The font and its character size in pixels. Glyphs are rendered at the
// size they are drawn (one texel a pixel), so they need neither mipmaps nor
// anisotropic filtering; osgText's defaults (trilinear, 16x anisotropy)
// make every glyph sample a many-tap one under llvmpipe.
std::pair<osg::ref_ptr<osgText::Font>, float> hud_font() {
    static const std::pair<osg::ref_ptr<osgText::Font>, float> font = [] {
        osg::ref_ptr<osgText::Font> f;
        float size = kTrueTypeSize;
        if (std::ifstream(kHudFontFile)) f = osgText::readRefFontFile(kHudFontFile);
        if (!f) {
            std::cerr << "warning: HUD font " << kHudFontFile
                      << " not found or not readable (Debian: fonts-dejavu-core; OSG's freetype "
                         "plugin): OpenSceneGraph's built-in 8x12 font is used instead\n";
            f = osgText::Font::getDefaultFont();
            size = kBuiltInSize;
        }
        f->setMinFilterHint(osg::Texture::LINEAR);
        f->setMagFilterHint(osg::Texture::LINEAR);
        f->setMaxAnisotropy(1.f);
        return std::make_pair(f, size);
    }();
    return font;
}

osg::ref_ptr<osgText::Text> text_block(osgText::Text::AlignmentType align) {
    const auto [font, size] = hud_font();
    osg::ref_ptr<osgText::Text> t = new osgText::Text;
    t->setFont(font.get());
    t->setCharacterSize(size);
    if (font != osgText::Font::getDefaultFont())
        t->setFontResolution(unsigned(size), unsigned(size));
    t->setLineSpacing(2.f / size);  // 2 pixels: the lines stay on whole pixels, sharp
    t->setColor({1.f, 1.f, 1.f, 1.f});
    // White on a translucent dark panel reads over the sand as over the
    // water. It replaces osgText's OUTLINE backdrop, whose shader takes ten
    // glyph samples a fragment: under llvmpipe two status lines cost
    // several milliseconds a frame; the panel's fragments take one.
    t->setDrawMode(osgText::Text::TEXT | osgText::Text::FILLEDBOUNDINGBOX);
    t->setBoundingBoxColor({0.f, 0.f, 0.f, 0.55f});
    t->setBoundingBoxMargin(4.f);
    // By default osgText draws every glyph twice, the second time only to
    // write depth; the HUD has no depth test, so that pass draws nothing.
    t->setEnableDepthWrites(false);
    t->setAlignment(align);
    return t;
}
}  // namespace

Hud::Hud(int width, int height) : camera_(new osg::Camera) {
    camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera_->setClearMask(0);  // drawn without the depth test: nothing to clear
    camera_->setRenderOrder(osg::Camera::POST_RENDER);
    camera_->setAllowEventFocus(false);
    camera_->setViewMatrix(osg::Matrix::identity());
    camera_->setNodeMask(kOverlayMask);
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    const osgText::Text::AlignmentType aligns[3] = {
        osgText::Text::LEFT_TOP, osgText::Text::LEFT_CENTER, osgText::Text::LEFT_BOTTOM};
    for (std::size_t b = 0; b < slots_.size(); ++b) {
        for (auto& t : slots_[b].copies) {
            t = text_block(aligns[b]);
            g->addDrawable(t.get());
        }
        apply_masks(slots_[b]);
    }
    osg::StateSet* ss = g->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    ss->setMode(GL_FOG, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
    camera_->addChild(g.get());
    resize(width, height);
}

void Hud::resize(int width, int height) {
    camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
    // Moving a text lays it out again: the texts move to the new size as
    // they are written again, in copies that no frame in flight draws.
    width_ = width;
    height_ = height;
    for (std::size_t b = 0; b < slots_.size(); ++b)
        if (slots_[b].chosen) set_text(Block(b), slots_[b].text);
}

void Hud::place(Block b, osgText::Text& t) const {
    switch (b) {
    case Block::TopLeft: t.setPosition({10.f, float(height_) - 10.f, 0.f}); break;
    case Block::Center: {
        // The lines aligned on their left, the block centred: osgText's
        // CENTER alignments centre each line on its own, which scatters a
        // table of keys. Whole pixels: the glyphs are drawn one texel a pixel.
        const float cx = float(width_ / 2);
        t.setPosition({cx, float(height_ / 2), 0.f});
        const osg::BoundingBox& box = t.getBoundingBox();
        if (box.valid())
            t.setPosition(
                {std::round(2 * cx - (box.xMin() + box.xMax()) / 2), float(height_ / 2), 0.f});
        break;
    }
    case Block::BottomLeft: t.setPosition({10.f, 10.f, 0.f}); break;
    }
}

void Hud::set_text(Block b, const std::string& text) {
    Slot& s = slot(b);
    const unsigned now = frames_.frame();
    // One new copy a frame: the one drawn longest ago, which no frame in
    // flight draws. Written again in the same frame, it is not yet drawn.
    if (!s.chosen || s.written != now) {
        s.current = (s.current + 1) % s.copies.size();
        s.written = now;
        s.chosen = true;
    }
    osgText::Text& t = *s.copies[s.current];
    t.setText(text);
    place(b, t);
    s.text = text;
    apply_masks(s);
}

std::string Hud::text(Block b) const { return slot(b).text; }

void Hud::show(Block b, bool on) {
    Slot& s = slot(b);
    s.shown = on;
    apply_masks(s);
}

bool Hud::shown(Block b) const { return slot(b).shown; }

const osgText::Text* Hud::drawn(Block b) const {
    const Slot& s = slot(b);
    return s.shown ? s.copies[s.current].get() : nullptr;
}

void Hud::apply_masks(Slot& s) {
    for (std::size_t i = 0; i < s.copies.size(); ++i)
        s.copies[i]->setNodeMask(s.shown && i == s.current ? ~0u : 0u);
}

}  // namespace gdl::viewer
