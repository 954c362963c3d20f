// gdlinfo: what a user asks first about an NPSGDL2 model.
#include "gdl/assembly.hpp"
#include "gdl/imageio.hpp"
#include "gdl/info.hpp"
#include "gdl/session.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <iostream>

namespace {

struct Settings {
    std::vector<std::string> inputs;
    std::vector<std::string> libraries;
    std::vector<std::string> include_dirs;
    bool json = false;
    bool werror = false;
    std::size_t max_warnings = 20;
};

bool is_assembly(const std::string& path) {
    const auto dot = path.rfind('.');
    if (dot == std::string::npos) return false;
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".assembly";
}

// An assembly (docs/assembly.md) is summarized as gdl2gltf converts it: in
// its rest posture, at its most detailed level, with its own libraries.
int run_assembly(const Settings& s) {
    gdl::LoadOptions opt;
    opt.include_dirs = s.include_dirs;
    opt.images = &gdl::osg_image_reader();
    gdl::Diagnostics diagnostics;
    gdl::DiagnosticPrinter printer([](const std::string& line) { std::cerr << line << "\n"; },
                                   s.max_warnings);
    diagnostics.on_report = std::ref(printer);
    gdl::Scene scene;
    try {
        const gdl::Assembly a = gdl::read_assembly(s.inputs[0]);
        gdl::AssemblySceneOptions options;
        options.load = opt;
        scene = gdl::build_scene(a, gdl::rest_posture(a), options, &diagnostics);
    } catch (const gdl::ParseError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    if (!printer.summary("gdlinfo").empty()) std::cerr << printer.summary("gdlinfo") << "\n";
    const auto info = gdl::summarize(scene);
    std::cout << (s.json ? gdl::to_json(info, diagnostics.all(), diagnostics.dropped())
                         : gdl::to_text(info, diagnostics.all(), diagnostics.dropped()));
    return s.werror && diagnostics.warning_count() ? 2 : 0;
}

int run(const Settings& s) {
    for (const auto& in : s.inputs)
        if (is_assembly(in)) {
            if (s.inputs.size() > 1 || !s.libraries.empty()) {
                std::cerr << "gdlinfo: error: an .assembly file is summarized on its own "
                             "(it names its own libraries)\n";
                return 1;
            }
            return run_assembly(s);
        }
    gdl::LoadOptions opt;
    opt.include_dirs = s.include_dirs;
    opt.images = &gdl::osg_image_reader();
    gdl::Session session(opt);
    gdl::DiagnosticPrinter printer([](const std::string& line) { std::cerr << line << "\n"; },
                                   s.max_warnings);
    session.diagnostics().on_report = std::ref(printer);
    try {
        for (const auto& lib : s.libraries) session.load(lib);
        for (const auto& in : s.inputs) session.load(in);
    } catch (const gdl::ParseError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    if (!printer.summary("gdlinfo").empty()) std::cerr << printer.summary("gdlinfo") << "\n";
    const auto info = gdl::summarize(session.scene());
    const auto& diags = session.diagnostics();
    std::cout << (s.json ? gdl::to_json(info, diags.all(), diags.dropped())
                         : gdl::to_text(info, diags.all(), diags.dropped()));
    return s.werror && session.diagnostics().warning_count() ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    Settings s;
    CLI::App app{"gdlinfo: summarize NPSGDL2 model files (primitives, vertices, triangles,\n"
                 "groups, materials, textures, bounds, warnings).\n\n"
                 "Exit status: 0 success, 1 usage error, 2 the input has an error\n"
                 "(or warnings, with --werror). Diagnostics go to standard error as\n"
                 "path:line:column: error: message."};
    app.add_option("files", s.inputs,
                   "NPSGDL2 files, loaded in one session; or one .assembly file (its rest posture)")
        ->required();
    app.add_option("-I,--include", s.include_dirs,
                   "directory searched for loadunit files and texture images (repeatable)")
        ->allow_extra_args(false);
    app.add_option("-l,--library", s.libraries,
                   "definitions file (materials, textures) loaded first (repeatable)")
        ->allow_extra_args(false);
    app.add_flag("--json", s.json, "print the report as JSON");
    app.add_flag("--werror", s.werror, "treat warnings as errors (exit 2)");
    app.add_option("--max-warnings", s.max_warnings,
                   "print at most this many warnings (0: all; the count is always given)")
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    try {
        return run(s);
    } catch (const std::exception& e) {
        std::cerr << "gdlinfo: error: " << e.what() << "\n";
        return 2;
    }
}
