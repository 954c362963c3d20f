// gdl::convert: what the gdl2gltf command does with its settings: one file,
// or a batch.
#include "gdl/convert.hpp"

#include "animate.hpp"
#include "batch.hpp"
#include "convert_file.hpp"

#include "gdl/assembly.hpp"
#include "gdl/length_unit.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace gdl {
namespace {

namespace fs = std::filesystem;

bool is_batch(const Settings& s) {
    if (s.inputs.size() > 1) return true;
    if (!s.output.empty() && s.output.back() == '/') return true;
    std::error_code ec;
    return (!s.inputs.empty() && fs::is_directory(s.inputs[0], ec)) ||
           fs::is_directory(s.output, ec);
}

}  // namespace

ExitCode convert(const Settings& settings) {
    if (settings.inputs.empty()) {
        std::cerr << tool_error("no input file (see --help)") << "\n";
        return ExitCode::Usage;
    }
    if (settings.output.empty()) {
        std::cerr << tool_error("no output given (-o FILE or -o DIR/)") << "\n";
        return ExitCode::Usage;
    }
    if (!(settings.scale > 0) || !std::isfinite(settings.scale)) {
        std::cerr << tool_error("--scale must be a positive number") << "\n";
        return ExitCode::Usage;
    }
    if (!settings.unit.empty() && !metres_per_unit(settings.unit)) {
        std::cerr << tool_error("--unit '" + settings.unit + "' is not one of " +
                                known_length_units())
                  << "\n";
        return ExitCode::Usage;
    }
    OutputFormat format = OutputFormat::Glb;
    const bool batch = is_batch(settings);
    if (!settings.animate.empty()) {
        if (batch || !settings.emit_jobs.empty()) {
            std::cerr << tool_error("--animate writes one file: give one .assembly and -o FILE.glb")
                      << "\n";
            return ExitCode::Usage;
        }
        return record_animation(settings);
    }
    if (!settings.world.empty()) {
        std::cerr << tool_error("--world is for --animate recordings") << "\n";
        return ExitCode::Usage;
    }
    if (!settings.emit_jobs.empty() && !batch) {
        std::cerr << tool_error(
                         "--emit-jobs needs batch mode (directories or several inputs, "
                         "-o OUTDIR/)")
                  << "\n";
        return ExitCode::Usage;
    }
    try {
        if (!settings.format.empty())
            format = format_from_name(settings.format);
        else if (!batch)
            format = format_from_path(settings.output);
    } catch (const Error& e) {
        std::cerr << tool_error(e.what()) << "\n";
        return ExitCode::Usage;
    }
    if (is_robot_format(format)) {
        // A robot description is an assembly's: refused before anything is
        // read, as a wrong argument.
        if (batch || !is_assembly_path(settings.inputs[0])) {
            std::cerr << tool_error(std::string("a ") +
                                    (format == OutputFormat::Urdf ? "URDF" : "MJCF") +
                                    " file describes a robot: give one .assembly input and -o "
                                    "FILE." +
                                    extension_of(format) +
                                    (batch ? "" : " ('" + settings.inputs[0] + "' is no assembly)"))
                      << "\n";
            return ExitCode::Usage;
        }
    }
    if (batch) return convert_batch(settings, format);

    // As in batch mode, the output's directory is made if need be.
    std::error_code ec;
    const fs::path parent = fs::path(settings.output).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec) && !fs::create_directories(parent, ec) &&
        ec) {
        std::cerr << tool_error("cannot write '" + settings.output +
                                "': cannot create directory '" + parent.string() +
                                "': " + ec.message())
                  << "\n";
        return ExitCode::OutputFailed;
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
        return ExitCode::Ok;
    case Outcome::NoGeometry: return ExitCode::Ok;
    case Outcome::InputFailed: return ExitCode::BadInput;
    case Outcome::OutputFailed: return ExitCode::OutputFailed;
    }
    return ExitCode::Internal;
}

}  // namespace gdl
