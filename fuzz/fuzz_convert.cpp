// libFuzzer target: the whole gdl2gltf pipeline on arbitrary bytes: parse and
// lower (decoding textures through OpenSceneGraph), flatten to the export
// model, and write glb, gltf (+ .bin, PNGs) or OBJ, picked by a hash of the
// input so each input always takes the same path.
//
// The converter library has no in-memory write entry point yet, so the
// output goes to a file on /dev/shm (RAM), is checked, and is removed.
// Checks: the load throws only ParseError; the export only gdl::Error; the
// write never fails; a .glb has a valid header, its length and a JSON chunk
// that parses, and no accessor bound is null (nlohmann writes NaN and
// infinity as null, which glTF forbids). The compact form of a terrain of
// triangles (LoadOptions::compact_triangles) gives the general load's error,
// diagnostics and .glb bytes, or gives up.
#include "scene_checks.hpp"

#include "gdl/convert.hpp"
#include "gdl/export_model.hpp"
#include "gdl/imageio.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>

namespace {

using gdl::fuzz::require;

std::vector<char> slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    require(bool(in), "the written output exists");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t le32(const char* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

void check_gltf_json(const nlohmann::json& doc) {
    require(doc.contains("asset"), "glTF has an asset");
    if (!doc.contains("accessors")) return;
    for (const auto& a : doc["accessors"])
        for (const char* key : {"min", "max"})
            if (a.contains(key))
                for (const auto& v : a[key]) require(v.is_number(), "accessor bounds are numbers");
}

void check_glb(const std::vector<char>& b) {
    require(b.size() >= 20, "glb holds a header and a chunk");
    require(std::memcmp(b.data(), "glTF", 4) == 0, "glb magic");
    require(le32(b.data() + 4) == 2, "glb version 2");
    require(le32(b.data() + 8) == b.size(), "glb length is the file's");
    const std::uint32_t json_length = le32(b.data() + 12);
    require(std::memcmp(b.data() + 16, "JSON", 4) == 0, "first chunk is JSON");
    require(20 + std::size_t(json_length) <= b.size(), "JSON chunk inside the file");
    check_gltf_json(nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + json_length));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    static const std::string fixtures = gdl::fuzz::fixtures_dir();
    static const std::string name = "fuzz.gdl";
    gdl::LoadOptions options;
    options.include_dirs = {fixtures};
    options.images = &gdl::osg_image_reader();
    options.max_include_depth = 8;
    // The compact form gdl2gltf loads a terrain of triangles in for glTF
    // (LoadOptions::compact_triangles) gives up, or the general load's error,
    // or the general load's diagnostics and .glb bytes (checked below).
    gdl::LoadOptions compact_options = options;
    compact_options.compact_triangles = true;
    std::optional<gdl::Session> compact(std::in_place, compact_options);
    std::string compact_error;
    try {
        compact->load_text(text, name, fixtures);
    } catch (const gdl::CompactFormUnsupported&) {
        compact.reset();
    } catch (const gdl::ParseError& e) {
        compact_error = e.what();
        compact.reset();
    }
    gdl::Session session(options);
    try {
        session.load_text(text, name, fixtures);
    } catch (const gdl::ParseError& e) {
        gdl::fuzz::check_diagnostic(e.diagnostic(), text, name);
        require(!compact, "the compact form fails where the general load fails");
        require(compact_error.empty() || compact_error == e.what(),
                "the compact form's error is the general load's");
        return 0;
    }
    require(compact_error.empty(), "the compact form fails only where the general load fails");
    gdl::fuzz::check_scene(session.scene());

    gdl::ExportOptions export_options;
    export_options.images = &gdl::osg_image_reader();
    export_options.keep_order = std::hash<std::string_view>{}(text)&4;
    gdl::ExportModel model;
    try {
        model = gdl::build_export_model(session.scene(), export_options, session.diagnostics());
    } catch (const gdl::Error&) {
        return 0;  // a texture that decoded at deftexture but not now: allowed, if odd
    }

    // The export writes every triangle a fixed picture of the scene shows,
    // but those of zero area (a repeated index).
    std::size_t shown_triangles = 0;
    gdl::for_each_shown(session.scene(), [&](const gdl::ShownNode& shown) {
        const gdl::Node& n = session.scene().nodes[shown.content];
        for (const gdl::Primitive& p : n.primitives)
            gdl::for_each_triangle_index(n, p,
                                         [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                                             shown_triangles += a != b && b != c && a != c;
                                         });
    });
    require(model.triangle_count() == shown_triangles, "the export has the scene's triangles");

    static const gdl::OutputFormat formats[] = {gdl::OutputFormat::Glb, gdl::OutputFormat::Gltf,
                                                gdl::OutputFormat::Obj};
    const gdl::OutputFormat format = formats[std::hash<std::string_view>{}(text) % 3];
    const std::string dir = gdl::fuzz::scratch_dir() + "/out";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/model." + gdl::extension_of(format);
    try {
        gdl::write_model(model, path, format);
    } catch (const gdl::OutputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        require(false, "writing to /dev/shm succeeds");
    }
    const std::vector<char> bytes = slurp(path);
    if (compact) {
        // Each load's diagnostics with its export's after them (a sphere
        // map's, say), as gdl2gltf prints them.
        const gdl::ExportModel compact_model =
            gdl::build_export_model(compact->scene(), export_options, compact->diagnostics());
        std::vector<std::string> general_messages, compact_messages;
        for (const gdl::Diagnostic& d : session.diagnostics().all())
            general_messages.push_back(gdl::format(d));
        for (const gdl::Diagnostic& d : compact->diagnostics().all())
            compact_messages.push_back(gdl::format(d));
        require(general_messages == compact_messages,
                "the compact form's diagnostics are the general load's");
        // The same file name in two folders: the glTF names its scene after it.
        for (const char* which : {"general", "compact"}) {
            std::filesystem::create_directories(dir + "/" + which);
            gdl::write_model(*which == 'g' ? model : compact_model,
                             dir + "/" + which + "/model.glb", gdl::OutputFormat::Glb);
        }
        require(slurp(dir + "/general/model.glb") == slurp(dir + "/compact/model.glb"),
                "the compact form writes the general load's .glb");
        std::filesystem::remove_all(dir + "/general");
        std::filesystem::remove_all(dir + "/compact");
    }
    if (format == gdl::OutputFormat::Glb) check_glb(bytes);
    if (format == gdl::OutputFormat::Gltf) check_gltf_json(nlohmann::json::parse(bytes));
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        std::filesystem::remove(entry.path(), ec);
    return 0;
}
