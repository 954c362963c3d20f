#include "gdl/viewer/render.hpp"

#include "gdl/exit_code.hpp"
#include "gdl/imageio.hpp"

#include <osg/Camera>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Timer>
#include <osgUtil/RenderBin>
#include <osgUtil/RenderLeaf>
#include <osgUtil/RenderStage>
#include <osgUtil/SceneView>
#include <osgViewer/Renderer>
#include <osgViewer/Viewer>

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace gdl::viewer {

ViewPoint home_view(const osg::BoundingSphere& bound, double fovy_deg) {
    const osg::Vec3d center = bound.valid() ? osg::Vec3d(bound.center()) : osg::Vec3d();
    const double radius = bound.valid() && bound.radius() > 0 ? bound.radius() : 1.0;
    osg::Vec3d dir(0.55, 0.45, 1.0);  // +Z toward the viewer, as GDL's default view
    dir.normalize();
    const double distance = radius / std::sin(osg::DegreesToRadians(fovy_deg) / 2) * 0.9;
    return {center + dir * distance, center, osg::Vec3d(0, 1, 0)};
}

osg::ref_ptr<osg::Node> default_light() {
    osg::ref_ptr<osg::Light> light = new osg::Light(0);
    osg::Vec3 from(0.45f, 1.f, 0.7f);
    from.normalize();
    light->setPosition(osg::Vec4(from, 0.f));
    light->setDiffuse({0.85f, 0.85f, 0.85f, 1.f});
    light->setSpecular({0.6f, 0.6f, 0.6f, 1.f});
    light->setAmbient({0.f, 0.f, 0.f, 1.f});
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    source->setName("gdlview default light");
    source->setLight(light.get());
    source->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
    osg::ref_ptr<osg::Group> g = new osg::Group;
    g->addChild(source.get());
    osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
    model->setAmbientIntensity({0.3f, 0.3f, 0.3f, 1.f});
    source->setStateSetModes(*g->getOrCreateStateSet(), osg::StateAttribute::ON);
    g->getOrCreateStateSet()->setAttributeAndModes(model.get(), osg::StateAttribute::ON);
    return g;
}

osg::ref_ptr<osg::GraphicsContext> make_context(int width, int height, bool pbuffer,
                                                const std::string& title) {
    const char* display = std::getenv("DISPLAY");
    // Without DISPLAY, OSG would try :0.0, which may be some other program's server.
    if (!display || !*display)
        throw DisplayError(
            "cannot open an OpenGL context: DISPLAY is not set "
            "(headless? run under xvfb-run -a -s \"-screen 0 1280x720x24\")");
    osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
    // OSG would open :0.0; xvfb-run -a serves :99 or above.
    traits->readDISPLAY();
    traits->setUndefinedScreenDetailsToDefaultScreen();
    traits->x = 0;
    traits->y = 0;
    traits->width = width;
    traits->height = height;
    traits->red = traits->green = traits->blue = 8;
    traits->depth = 24;
    traits->doubleBuffer = !pbuffer;
    traits->pbuffer = pbuffer;
    traits->windowDecoration = !pbuffer;
    traits->windowName = title;
    osg::ref_ptr<osg::GraphicsContext> gc =
        osg::GraphicsContext::createGraphicsContext(traits.get());
    if (!gc && pbuffer) {  // some GLX servers have no pbuffers: an undecorated window will do
        traits->pbuffer = false;
        traits->doubleBuffer = true;
        gc = osg::GraphicsContext::createGraphicsContext(traits.get());
    }
    if (!gc || !gc->valid()) {
        const char* d = std::getenv("DISPLAY");
        throw DisplayError(std::string("cannot open an OpenGL context on DISPLAY=") +
                           (d ? d : "(unset)") +
                           " (headless? run under xvfb-run -a -s \"-screen 0 1280x720x24\")");
    }
    return gc;
}

void prefer_brilinear_filtering() {
    ::setenv("GALLIVM_PERF", "brilinear", /*overwrite=*/0);  // a value already set stays
}

namespace {

// OSG's default opaque order is the cull traversal's (the first drawable of
// each state, then the rest of that state), which draws the world before
// the robot standing on it.
class SmallestFirst : public osgUtil::RenderBin::SortCallback {
public:
    void sortImplementation(osgUtil::RenderBin* bin) override {
        bin->copyLeavesFromStateGraphListToRenderLeafList();
        osgUtil::RenderBin::RenderLeafList& leaves = bin->getRenderLeafList();
        std::stable_sort(leaves.begin(), leaves.end(),
                         [](const osgUtil::RenderLeaf* a, const osgUtil::RenderLeaf* b) {
                             return a->_drawable->getBound().radius() <
                                    b->_drawable->getBound().radius();
                         });
    }
};

}  // namespace

void draw_ground_last(osgViewer::Viewer& viewer) {
    auto* renderer = dynamic_cast<osgViewer::Renderer*>(viewer.getCamera()->getRenderer());
    if (!renderer) return;
    osg::ref_ptr<SmallestFirst> sort = new SmallestFirst;
    // Two scene views: with a draw thread, one is culled while the other draws.
    for (unsigned i = 0; i < 2; ++i)
        if (osgUtil::SceneView* view = renderer->getSceneView(i))
            view->getRenderStage()->setSortCallback(sort.get());
}

void FrameGrab::operator()(osg::RenderInfo& info) const {
    const osg::Viewport* vp = info.getCurrentCamera()->getViewport();
    const int w = vp ? int(vp->width()) : 0, h = vp ? int(vp->height()) : 0;
    image_.width = w;
    image_.height = h;
    image_.components = 3;
    image_.pixels.assign(std::size_t(w) * std::size_t(h) * 3, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(info.getState()->getGraphicsContext()->getTraits()->doubleBuffer ? GL_BACK
                                                                                  : GL_FRONT);
    // glReadPixels gives row 0 at the bottom: gdl::Image's order.
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, image_.pixels.data());
    ready_ = true;
}

Image FrameGrab::take() {
    ready_ = false;
    return std::move(image_);
}

Image render_offscreen(osg::Node* scene, const Snapshot& s) {
    osgViewer::Viewer viewer;
    viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
    osg::ref_ptr<osg::GraphicsContext> gc = make_context(s.width, s.height, true);
    osg::Camera* cam = viewer.getCamera();
    cam->setGraphicsContext(gc.get());
    cam->setViewport(0, 0, s.width, s.height);
    cam->setClearColor(s.clear);
    const GLenum buffer = gc->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
    cam->setDrawBuffer(buffer);
    cam->setReadBuffer(buffer);
    cam->setProjectionMatrixAsPerspective(s.fovy_deg, double(s.width) / s.height, 1.0, 10000.0);
    const ViewPoint v = s.view ? *s.view : home_view(scene->getBound(), s.fovy_deg);
    cam->setViewMatrixAsLookAt(v.eye, v.center, v.up);
    viewer.setLightingMode(osg::View::NO_LIGHT);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    if (s.default_light) {
        osg::ref_ptr<osg::Node> light = default_light();
        light->asGroup()->addChild(scene);
        root->addChild(light.get());
    } else {
        root->addChild(scene);
    }
    osg::ref_ptr<osg::Group> extra = new osg::Group;
    root->addChild(extra.get());
    viewer.setSceneData(root.get());
    viewer.realize();
    if (s.prepare) s.prepare(viewer, *extra);
    osg::ref_ptr<FrameGrab> grab = new FrameGrab;
    for (int i = 0; i < s.frames; ++i) viewer.frame();
    cam->setFinalDrawCallback(grab.get());
    viewer.frame();
    cam->setFinalDrawCallback(nullptr);
    return grab->take();
}

void write_png(const Image& image, const std::string& path) {
    const std::vector<std::uint8_t> png = encode_png(image);
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (out) out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
        if (out) out.close();
        if (!out) {
            const int err = errno;
            std::remove(tmp.c_str());
            throw OutputError(path + ": cannot be written: " + std::strerror(err));
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        std::remove(tmp.c_str());
        throw OutputError(path + ": cannot be written: " + std::strerror(err));
    }
}

void parse_size(const std::string& text, int& width, int& height) {
    int w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 16384 ||
        h > 16384)
        throw UsageError("--size wants WxH, e.g. 1280x720, got '" + text + "'");
    width = w;
    height = h;
}

void print_frame_rate(osgViewer::Viewer& viewer, int frames, int width, int height,
                      const char* tool) {
    viewer.frame();
    const osg::Timer_t start = osg::Timer::instance()->tick();
    const std::clock_t cpu_start = std::clock();
    for (int i = 0; i < frames; ++i) viewer.frame();
    const double seconds = osg::Timer::instance()->delta_s(start, osg::Timer::instance()->tick());
    const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    std::printf("%s: %d frames at %dx%d in %.3f s (cpu %.3f s, %.2f ms a frame): %.1f frames/s\n",
                tool, frames, width, height, seconds, cpu, 1000 * cpu / frames, frames / seconds);
}

}  // namespace gdl::viewer
