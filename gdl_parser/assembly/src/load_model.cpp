#include "gdl/load_model.hpp"

#include "gdl/assembly.hpp"
#include "gdl/assembly_scene.hpp"
#include "gdl/exit_code.hpp"

#include <algorithm>

namespace gdl {
namespace {

Scene load_assembly(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics) {
    const Assembly assembly = read_assembly(path);
    AssemblySceneOptions scene_options;
    scene_options.lod_level = 0;
    scene_options.load = options;
    // Loaded once into the live scene, which starts in the rest posture.
    return AssemblyScene::load(assembly, scene_options, &diagnostics).scene();
}

}  // namespace

Scene load_models(const std::vector<std::string>& paths, const LoadOptions& options,
                  Diagnostics& diagnostics, const std::vector<std::string>& libraries) {
    if (paths.size() == 1 && is_assembly_path(paths[0]))
        return load_assembly(paths[0], options, diagnostics);
    if (std::any_of(paths.begin(), paths.end(), is_assembly_path))
        throw UsageError("an .assembly file is loaded on its own (it is a whole scene)");
    Session session(options);
    // Each diagnostic passes through `diagnostics` as it is made, so that
    // its counts (warnings, those beyond Diagnostics::kKept) are the
    // session's own.
    session.diagnostics().pass_to(diagnostics);
    for (const std::string& library : libraries) session.load(library);
    for (const std::string& path : paths) session.load(path);
    return std::move(session.scene());
}

Scene load_model(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics,
                 const std::vector<std::string>& libraries) {
    return load_models({path}, options, diagnostics, libraries);
}

Scene load_model_compact(const std::string& path, const LoadOptions& options,
                         Diagnostics& diagnostics, const std::vector<std::string>& libraries) {
    if (is_assembly_path(path) || options.compact_triangles)
        return load_model(path, options, diagnostics, libraries);
    LoadOptions compact = options;
    compact.compact_triangles = true;
    Diagnostics held;
    std::vector<Diagnostic> made;
    bool passing = false;  // the compact form can no longer give up
    held.on_report = [&](const Diagnostic& d) {
        if (passing)
            diagnostics.report(d);
        else
            made.push_back(d);
    };
    // Held back, each is made in full; passed straight on, only those
    // `diagnostics` wants.
    held.wants = [&](Severity s) { return !passing || diagnostics.wanted(s); };
    held.on_skipped = [&](Severity s) { diagnostics.skip(s); };
    auto pass_on = [&] {
        for (Diagnostic& d : made) diagnostics.report(std::move(d));
        made.clear();
    };
    // The file itself read whole as a terrain (a terrain of non-planar
    // quads warns for most of them): what is held goes on, and the rest
    // goes straight through.
    compact.on_terrain_read = [&](const std::string& file) {
        if (file != path) return;
        pass_on();
        passing = true;
    };
    try {
        Scene scene = load_model(path, compact, held, libraries);
        pass_on();
        return scene;
    } catch (const CompactFormUnsupported&) {
        // Read again the general way, which reports its own diagnostics.
    } catch (...) {
        pass_on();  // then the error, as load_model would have thrown it
        throw;
    }
    return load_model(path, options, diagnostics, libraries);
}

}  // namespace gdl
