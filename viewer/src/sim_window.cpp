#include "gdl/viewer/sim_window.hpp"

#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/overlays.hpp"
#include "gdl/viewer/render.hpp"
#include "sim_keys.hpp"
#include "sim_scene.hpp"

#include "gdl/exit_code.hpp"

#include <osgViewer/Viewer>

#include <iostream>

namespace gdl::viewer {

const char* sim_window_keys() {
    return "  Esc          quit\n"
           "  F1           statistics\n"
           "  F2           texturing on/off\n"
           "  F3           fog: the underwater look\n"
           "  b            back-face culling on/off (on, as the 1994 simulation)\n"
           "  Up / Down    commanded speed +/- 20% (0..100%)\n"
           "  Left / Right turn: +/- 10 degrees per second\n"
           "  g            next gait (tripod, wave, ripple)\n"
           "  m            next foot placement (1994, improved)\n"
           "  r            reset: back to rest at the start\n"
           "  q / a        camera boom: base joint +/- 10 degrees\n"
           "  w / s        camera boom: link 1 +/- 5 degrees\n"
           "  e / d        camera boom: link 2 +/- 5 degrees\n"
           "  c            follow the robot on/off\n"
           "  f            show each foot's segments and contact points\n"
           "  l            robot's level of detail: by distance, then each level\n"
           "  h            this help\n";
}

int run_sim_window(const SimWindowSettings& settings) {
    prefer_brilinear_filtering();  // before the first context: render.hpp
    const auto scene = std::make_unique<SimScene>(settings);
    scene->set_fog(settings.fog);
    scene->set_show_feet(settings.show_feet);
    if (!settings.screenshot.empty()) {
        scene->run_for(settings.duration_s);
        Snapshot shot;
        shot.width = settings.width;
        shot.height = settings.height;
        shot.clear = scene->clear_color();
        shot.view = scene->follow_view();
        shot.default_light = false;  // SimScene brings gdlview's light
        // The window's drawing order, so that the picture is the window's.
        shot.prepare = [](osgViewer::Viewer& viewer, osg::Group&) { draw_ground_last(viewer); };
        write_png(render_offscreen(scene->root(), shot), settings.screenshot);
        if (!settings.quiet) std::cerr << "aquasim: " << scene->status_line() << '\n';
        return 0;
    }
    osgViewer::Viewer viewer;
    // OSG's default threading (a draw thread on two cores or more): the
    // next frame's simulation steps and cull run while llvmpipe
    // rasterizes and presents this one. Single-threaded, they took
    // turns. What the keys change while a frame draws is DYNAMIC.
    osg::ref_ptr<osg::GraphicsContext> gc =
        make_context(settings.width, settings.height, false, "aquasim");
    setup_sim_view(viewer, *scene, gc.get(), settings.width, settings.height);
    viewer.realize();
    if (!viewer.isRealized()) throw DisplayError("the aquasim window could not be opened");
    if (settings.frames <= 0) return viewer.run();
    // A frame-rate measurement of the walk: every frame steps the
    // simulation to real time and poses the robot, as when watched.
    print_frame_rate(viewer, settings.frames, settings.width, settings.height, "aquasim");
    return 0;
}

}  // namespace gdl::viewer
