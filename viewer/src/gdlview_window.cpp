#include "gdlview_window.hpp"

#include "inspector.hpp"

#include <osgViewer/Viewer>

namespace gdl::viewer {

int run_window(osg::Group* models_root, std::vector<LoadedModel>& models,
               const GdlviewSettings& settings) {
    osgViewer::Viewer viewer;
    osg::ref_ptr<osg::GraphicsContext> gc = make_context(settings.width, settings.height, false);
    osg::ref_ptr<Inspector> inspector =
        setup_gdlview_view(viewer, gc.get(), models_root, models, settings);
    viewer.realize();
    if (!viewer.isRealized()) throw DisplayError("the gdlview window could not be opened");
    if (settings.pick) inspector->click(viewer, settings.pick_x, settings.pick_y);
    if (settings.frames <= 0) return viewer.run();
    print_frame_rate(viewer, settings.frames, settings.width, settings.height, "gdlview");
    return 0;
}

}  // namespace gdl::viewer
