// gdl::convert: what the gdl2gltf command does with its settings.
#include "conversion.hpp"

#include "gdl/assembly.hpp"
#include "gdl/imageio.hpp"
#include "gdl/session.hpp"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>

namespace gdl {
namespace {

namespace fs = std::filesystem;

// The parser decodes each texture at its `deftexture` (to report a bad image
// at its line); the converter needs the pixels again to write PNGs. This
// keeps them from the first decode.
class CachingImageReader : public ImageReader {
public:
    explicit CachingImageReader(const ImageReader& inner) : inner_(inner) {}
    Image read(const std::string& path) const override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = cache_.find(path);
            if (it != cache_.end()) return it->second;
        }
        Image image = inner_.read(path);
        std::lock_guard<std::mutex> lock(mutex_);
        cache_.emplace(path, image);
        return image;
    }

private:
    const ImageReader& inner_;
    mutable std::mutex mutex_;
    mutable std::map<std::string, Image> cache_;
};

std::string tool_error(const std::string& message) { return "gdl2gltf: error: " + message; }

// An assembly (docs/assembly.md) converts in its rest posture, at its most
// detailed level, into one scene whose node tree is its frame tree. It names
// its own libraries; --library files are not loaded for it.
Scene load_assembly_scene(const std::string& input, const LoadOptions& options,
                          Diagnostics& diagnostics) {
    const Assembly assembly = read_assembly(input);
    AssemblySceneOptions scene_options;
    scene_options.lod_level = 0;
    scene_options.load = options;
    return build_scene(assembly, rest_posture(assembly), scene_options, &diagnostics);
}

bool is_batch(const Settings& s) {
    if (s.inputs.size() > 1) return true;
    if (!s.output.empty() && s.output.back() == '/') return true;
    std::error_code ec;
    return (!s.inputs.empty() && fs::is_directory(s.inputs[0], ec)) ||
           fs::is_directory(s.output, ec);
}

}  // namespace

FileReport convert_file(const Settings& settings, const std::string& input,
                        const std::string& output, OutputFormat format, bool write_empty,
                        const std::function<void(const std::string&)>& print) {
    FileReport report;
    CachingImageReader images(osg_image_reader());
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
        scene = is_assembly_path(input) ? load_assembly_scene(input, options, diagnostics)
                                   : load_scene(input, settings.libraries, options, &diagnostics);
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

int convert(const Settings& settings) {
    if (settings.inputs.empty()) {
        std::cerr << tool_error("no input file (see --help)") << "\n";
        return kExitUsage;
    }
    if (settings.output.empty()) {
        std::cerr << tool_error("no output given (-o FILE or -o DIR/)") << "\n";
        return kExitUsage;
    }
    if (!(settings.scale > 0) || !std::isfinite(settings.scale)) {
        std::cerr << tool_error("--scale must be a positive number") << "\n";
        return kExitUsage;
    }
    OutputFormat format = OutputFormat::Glb;
    const bool batch = is_batch(settings);
    if (!settings.animate.empty()) {
        if (batch || !settings.emit_jobs.empty()) {
            std::cerr << tool_error("--animate writes one file: give one .assembly and -o FILE.glb")
                      << "\n";
            return kExitUsage;
        }
        return record_animation(settings);
    }
    if (!settings.world.empty()) {
        std::cerr << tool_error("--world is for --animate recordings") << "\n";
        return kExitUsage;
    }
    if (!settings.emit_jobs.empty() && !batch) {
        std::cerr << tool_error("--emit-jobs needs batch mode (directories or several inputs, "
                                "-o OUTDIR/)")
                  << "\n";
        return kExitUsage;
    }
    try {
        if (!settings.format.empty()) format = format_from_name(settings.format);
        else if (!batch) format = format_from_path(settings.output);
    } catch (const Error& e) {
        std::cerr << tool_error(e.what()) << "\n";
        return kExitUsage;
    }
    if (batch) return convert_batch(settings, format);

    // As in batch mode, the output's directory is made if need be.
    std::error_code ec;
    const fs::path parent = fs::path(settings.output).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec) && !fs::create_directories(parent, ec) &&
        ec) {
        std::cerr << tool_error("cannot write '" + settings.output + "': cannot create directory '" +
                                parent.string() + "': " + ec.message())
                  << "\n";
        return kExitOutput;
    }
    auto print = [](const std::string& message) { std::cerr << message << std::endl; };
    const auto start = std::chrono::steady_clock::now();
    const FileReport r = convert_file(settings, settings.inputs[0], settings.output, format,
                                      !settings.skip_empty, print);
    switch (r.outcome) {
    case Outcome::Converted:
        if (!settings.quiet) {
            const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
            char line[64];
            std::snprintf(line, sizeof line, " triangles) in %.2f s", took.count());
            print("gdl2gltf: wrote " + settings.output + " (" + std::to_string(r.triangles) + line);
        }
        return kExitOk;
    case Outcome::NoGeometry: return kExitOk;
    case Outcome::InputFailed: return kExitInput;
    case Outcome::OutputFailed: return kExitOutput;
    }
    return kExitInternal;
}

}  // namespace gdl
