// gdlinfo: what a user asks first about an NPSGDL2 model.
#include "gdl/assembly.hpp"
#include "gdl/assembly_scene.hpp"
#include "gdl/imageio.hpp"
#include "gdl/info.hpp"
#include "gdl/session.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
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

// Loads the inputs (after the libraries) in one session, or one assembly as
// gdl2gltf converts it (docs/assembly.md: its rest posture, its most detailed
// level, its own libraries), and reports on the scene.
int run(const Settings& s) {
    const bool assembly = std::any_of(s.inputs.begin(), s.inputs.end(), gdl::is_assembly_path);
    if (assembly && (s.inputs.size() > 1 || !s.libraries.empty())) {
        std::cerr << "gdlinfo: error: an .assembly file is summarized on its own "
                     "(it names its own libraries)\n";
        return 1;
    }
    gdl::LoadOptions opt;
    opt.include_dirs = s.include_dirs;
    opt.images = &gdl::osg_image_reader();
    gdl::DiagnosticPrinter printer([](const std::string& line) { std::cerr << line << "\n"; },
                                   s.max_warnings);
    gdl::Session session(opt);
    gdl::Diagnostics assembly_diagnostics;
    gdl::Diagnostics& diags = assembly ? assembly_diagnostics : session.diagnostics();
    diags.on_report = std::ref(printer);
    gdl::Scene assembled;
    try {
        if (assembly) {
            const gdl::Assembly a = gdl::read_assembly(s.inputs[0]);
            gdl::AssemblySceneOptions options;
            options.load = opt;
            assembled = gdl::AssemblyScene::load(a, options, &diags).scene();  // rest posture
        } else {
            for (const auto& lib : s.libraries) session.load(lib);
            for (const auto& in : s.inputs) session.load(in);
        }
    } catch (const gdl::ParseError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    if (!printer.summary("gdlinfo").empty()) std::cerr << printer.summary("gdlinfo") << "\n";
    const auto info = gdl::summarize(assembly ? assembled : session.scene());
    std::cout << (s.json ? gdl::to_json(info, diags.all(), diags.dropped())
                         : gdl::to_text(info, diags.all(), diags.dropped()));
    return s.werror && diags.warning_count() ? 2 : 0;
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
