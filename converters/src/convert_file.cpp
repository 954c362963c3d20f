// One file's conversion: load (a model or an assembly), flatten, write.
#include "convert_file.hpp"

#include "gdl/caching_image_reader.hpp"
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
    try {
        scene = load_model(input, options, diagnostics, settings.libraries);
        if (fail_on_warnings()) return report;
        ExportOptions export_options;
        export_options.keep_order = settings.keep_order;
        export_options.scale = settings.scale;
        export_options.images = &images;
        model = build_export_model(scene, export_options, diagnostics);
        if (fail_on_warnings()) return report;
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
