// gdl2gltf ROBOT.assembly --animate WALK.json: a walk recorded without the
// simulation, through the same library call aquasim --record makes.
#include "animate.hpp"
#include "convert_file.hpp"

#include "gdl/imageio.hpp"
#include "gdl/session.hpp"
#include "gdl/walk_recording.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace gdl {

ExitCode record_animation(const Settings& s) {
    auto error = [](const std::string& m) { std::cerr << "gdl2gltf: error: " << m << "\n"; };
    if (s.inputs.size() != 1 || !is_assembly_path(s.inputs[0])) {
        error("--animate needs one .assembly input");
        return ExitCode::Usage;
    }
    if (!(s.angle_tolerance >= 0) || !(s.position_tolerance >= 0)) {
        error("--angle-tolerance and --position-tolerance must not be negative");
        return ExitCode::Usage;
    }
    Diagnostics diagnostics;
    diagnostics.on_report = [&](const Diagnostic& d) {
        if (!s.quiet || d.severity == Severity::Error) std::cerr << format(d) << "\n";
    };
    RecordingOptions options;
    options.reduction = {s.angle_tolerance, s.position_tolerance};
    options.scale = s.scale;
    options.load.include_dirs = s.include_dirs;
    options.load.images = &osg_image_reader();
    std::vector<std::unique_ptr<Scene>> scenes;
    RecordedWorld world;
    RecordingReport report;
    try {
        const Assembly assembly = read_assembly(s.inputs[0]);
        const std::vector<PostureSample> samples = read_posture_samples(assembly, s.animate);
        for (const std::string& w : s.world) {
            scenes.push_back(
                std::make_unique<Scene>(load_scene(w, s.libraries, options.load, &diagnostics)));
            world.scenes.push_back(scenes.back().get());
        }
        options.world = &world;
        if (s.werror && diagnostics.warning_count() > 0) {
            error("warnings treated as errors (--werror); nothing written");
            return ExitCode::BadInput;
        }
        report = write_walk_recording(assembly, samples, s.output, options, &diagnostics);
    } catch (const OutputError& e) {
        error(e.what());
        return ExitCode::OutputFailed;
    } catch (const ParseError& e) {
        std::cerr << e.what() << "\n";
        return ExitCode::BadInput;
    } catch (const Error& e) {
        error(e.what());
        return ExitCode::BadInput;
    }
    if (!s.quiet) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "gdl2gltf: wrote %s: %zu samples over %.3f s, %zu channels, %zu keys "
                      "(max error %.4g deg, %.4g), %zu triangles",
                      s.output.c_str(), report.samples, report.duration, report.channels,
                      report.keys, report.max_angle_error_deg, report.max_position_error,
                      report.triangles);
        std::cerr << line << "\n";
    }
    return ExitCode::Ok;
}

}  // namespace gdl
