// One file's conversion: load (a model or an assembly), flatten, write.
#include "convert_file.hpp"

#include "robot/robot_writers.hpp"
#include "source_unit.hpp"

#include "gdl/assembly.hpp"
#include "gdl/assembly_scene.hpp"
#include "gdl/caching_image_reader.hpp"
#include "gdl/length_unit.hpp"
#include "gdl/imageio.hpp"
#include "gdl/load_model.hpp"

#include <filesystem>

namespace gdl {

namespace fs = std::filesystem;

std::string tool_error(const std::string& message) { return "gdl2gltf: error: " + message; }

FileReport convert_file(const Settings& settings, const std::string& input,
                        const std::string& output, OutputFormat format, bool write_empty,
                        const std::function<void(const std::string&)>& print) {
    FileReport report;
    CachingImageReader images(osg_image_reader());  // the export reads the pixels again
    LoadOptions options;
    options.include_dirs = settings.include_dirs;
    options.images = &images;
    Diagnostics diagnostics;
    DiagnosticPrinter printer(print, settings.max_warnings);
    diagnostics.on_report = [&](const Diagnostic& d) {
        if (d.severity == Severity::Warning) ++report.warnings;
        if (!settings.quiet || d.severity == Severity::Error) printer(d);
    };
    // A warning neither printed nor kept is only counted (a terrain of
    // non-planar quads makes one for most of its polygons).
    diagnostics.wants = [&](Severity s) {
        return (!settings.quiet || s == Severity::Error) && printer.shows(s);
    };
    diagnostics.on_skipped = [&](Severity s) {
        if (s == Severity::Warning) ++report.warnings;
        if (!settings.quiet) printer.skip(s);
    };
    struct Summary {  // "N more warnings not shown", however the conversion ends
        const DiagnosticPrinter& printer;
        const std::function<void(const std::string&)>& print;
        std::string input;
        ~Summary() {
            if (printer.held_back()) print(printer.summary("gdl2gltf: " + input));
        }
    } summary{printer, print, input};
    auto fail_on_warnings = [&]() {
        if (!settings.werror || report.warnings == 0) return false;
        print(tool_error(input + ": warnings treated as errors (--werror); nothing written"));
        report.outcome = Outcome::InputFailed;
        return true;
    };

    // Never write over a file being read: an output named like the input or
    // a library (or a link to one) would destroy it.
    std::vector<std::string> reads = settings.libraries;
    reads.push_back(input);
    for (const std::string& r : reads) {
        std::error_code ec;
        if (fs::equivalent(r, output, ec)) {
            print(tool_error("cannot write '" + output + "': it is the input file '" + r +
                             "'; nothing written"));
            report.outcome = Outcome::OutputFailed;
            return report;
        }
    }

    ExportModel model;
    Scene scene;
    RobotModel robot;
    try {
        ExportOptions export_options;
        export_options.keep_order = settings.keep_order;
        export_options.scale = settings.scale;
        export_options.images = &images;
        // glTF is in metres (the other formats declare no unit and keep the
        // numbers): the unit the user states, or the input declares, gives
        // the root node's scale.
        if (format == OutputFormat::Glb || format == OutputFormat::Gltf) {
            // --scale without --unit is the user's own: the numbers' unit is theirs.
            const std::string unit = !settings.unit.empty() ? settings.unit
                                     : settings.scale == 1  ? declared_unit(input)
                                                            : std::string();
            if (metres_per_unit(unit)) {
                export_options.source_unit = unit;
            } else if (!unit.empty()) {
                throw Error("the assembly's unit '" + unit + "' is not one of " +
                            known_length_units() + "; give --unit");
            }
        }
        if (is_robot_format(format)) {
            // A robot description: its assembly's frames, and its rest
            // posture flattened in metres.
            if (!is_assembly_path(input))
                throw Error("only an .assembly can be exported as URDF or MJCF");
            const Assembly assembly = read_assembly(input);
            const std::optional<double> unit = metres_per_unit(assembly.units);
            if (!unit)
                throw Error("the assembly's unit '" + assembly.units + "' is not one of " +
                            known_length_units() + "; URDF and MJCF need metres");
            AssemblySceneOptions scene_options;
            scene_options.load = options;
            scene = AssemblyScene::load(assembly, scene_options, &diagnostics).scene();
            if (fail_on_warnings()) return report;
            export_options.scale = *unit;
            model = build_export_model(scene, export_options, diagnostics);
            if (fail_on_warnings()) return report;
            robot = build_robot_model(assembly, model, *unit);
        } else {
            // glTF leaves flat facets' normals out: a terrain of triangles
            // need not hold them (nor a record for each triangle).
            const bool gltf = format == OutputFormat::Glb || format == OutputFormat::Gltf;
            scene = gltf ? load_model_compact(input, options, diagnostics, settings.libraries)
                         : load_model(input, options, diagnostics, settings.libraries);
            if (fail_on_warnings()) return report;
            model = build_export_model(scene, export_options, diagnostics);
            if (fail_on_warnings()) return report;
        }
    } catch (const ParseError& e) {
        print(e.what());  // already `path:line:col: error: ...` with the caret
        report.outcome = Outcome::InputFailed;
        return report;
    } catch (const Error& e) {
        print(tool_error(input + ": " + e.what()));
        report.outcome = Outcome::InputFailed;
        return report;
    } catch (const std::bad_alloc&) {
        print(tool_error(input + ": out of memory"));
        report.outcome = Outcome::InputFailed;
        return report;
    }

    report.triangles = model.triangle_count();
    if (model.roots.empty()) {
        if (!write_empty) {
            report.outcome = Outcome::NoGeometry;
            return report;
        }
        if (!settings.quiet)
            print("gdl2gltf: warning: " + input + ": no geometry; the output is an empty scene");
    }
    try {
        if (format == OutputFormat::Urdf)
            write_urdf(robot, output);
        else if (format == OutputFormat::Mjcf)
            write_mjcf(robot, output);
        else
            write_model(model, output, format);
    } catch (const Error& e) {
        print(tool_error(e.what()));
        report.outcome = Outcome::OutputFailed;
    } catch (const std::bad_alloc&) {
        print(tool_error(output + ": out of memory"));
        report.outcome = Outcome::OutputFailed;
    }
    return report;
}

}  // namespace gdl
