// libFuzzer target: the parser and the lowering on arbitrary bytes.
//
// The input is a GDL2 file held in memory (gdl::Session::load_text), named
// "fuzz.gdl" and resolved against fixtures/, so `loadunit "unit.gdl"` and
// `deftexture t "checker.rgb"` find real files. Images are only checked to
// exist here (fuzz_convert decodes them). The contract under test: the load
// either succeeds with a scene whose invariants hold, or throws ParseError
// with a diagnostic inside the text; anything else (another exception, a
// crash, a sanitizer report, a hang) is a bug.
#include "scene_checks.hpp"

#include "gdl/session.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    static const std::string fixtures = gdl::fuzz::fixtures_dir();
    static const std::string name = "fuzz.gdl";
    gdl::LoadOptions options;
    options.include_dirs = {fixtures};
    options.max_include_depth = 8;
    gdl::Session session(options);
    try {
        session.load_text(text, name, fixtures);
        gdl::fuzz::check_scene(session.scene());
    } catch (const gdl::ParseError& e) {
        gdl::fuzz::check_diagnostic(e.diagnostic(), text, name);
    }
    for (const gdl::Diagnostic& d : session.diagnostics().all())
        gdl::fuzz::check_diagnostic(d, text, name);
    return 0;
}
