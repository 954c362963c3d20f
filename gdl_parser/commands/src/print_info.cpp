// gdlinfo's work (gdl/commands.hpp).
#include "gdl/commands.hpp"

#include "gdl/assembly.hpp"
#include "gdl/info.hpp"
#include "gdl/load_model.hpp"

#include <algorithm>
#include <iostream>

namespace gdl {

// An assembly is reported as gdl2gltf converts it (docs/assembly.md: its
// rest posture, its most detailed level, its own libraries).
ExitCode print_info(const InfoSettings& s) {
    const bool assembly = std::any_of(s.inputs.begin(), s.inputs.end(), is_assembly_path);
    if (assembly && (s.inputs.size() > 1 || !s.libraries.empty()))
        throw UsageError("an .assembly file is summarized on its own (it names its own libraries)");
    LoadOptions options;
    options.include_dirs = s.include_dirs;
    options.images = s.images;
    DiagnosticPrinter printer([](const std::string& line) { std::cerr << line << "\n"; },
                              s.max_warnings);
    Diagnostics diagnostics;
    printer.attach(diagnostics);
    const Scene scene = load_models(s.inputs, options, diagnostics, s.libraries);
    if (!printer.summary("gdlinfo").empty()) std::cerr << printer.summary("gdlinfo") << "\n";
    const SceneInfo info = summarize(scene);
    std::cout << (s.json ? to_json(info, diagnostics.all(), diagnostics.dropped())
                         : to_text(info, diagnostics.all(), diagnostics.dropped()));
    return s.werror && diagnostics.warning_count() ? ExitCode::BadInput : ExitCode::Ok;
}

}  // namespace gdl
