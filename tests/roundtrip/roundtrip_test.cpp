// Round trips over every .gdl file in the repository (models/, tests/, fuzz/):
// parse -> print (gdlfmt's canonical form) -> parse gives the same model, the
// canonical form is a fixed point of the printer, and a file in error keeps
// its error (the same message) through the printer.
#include "gdl/diagnostics.hpp"
#include "gdl/imageio.hpp"
#include "gdl/printer.hpp"
#include "gdl/scene.hpp"
#include "gdl/session.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> repository_gdl_files() {
    std::vector<std::string> out;
    for (const char* top : {"models", "tests", "fuzz"}) {
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(top, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
            if (it->path().extension() == ".gdl" && it->is_regular_file())
                out.push_back(it->path().generic_string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The libraries a file is meant to be loaded after: none, then the shared
// definitions beside it or of the Aquarobot (as the 1994 simulation loaded
// materials.gdl and textures.gdl before the models).
std::vector<std::vector<std::string>> library_choices(const std::string& path) {
    std::vector<std::vector<std::string>> out{{}};
    const fs::path dir = fs::path(path).parent_path();
    for (const fs::path& d : {dir, fs::path("models/aquarobot")}) {
        std::vector<std::string> libs;
        for (const char* name : {"materials.gdl", "textures.gdl"}) {
            const fs::path l = d / name;
            if (fs::is_regular_file(l) && l != fs::path(path)) libs.push_back(l.generic_string());
        }
        if (!libs.empty()) out.push_back(libs);
    }
    return out;
}

struct Loaded {
    std::unique_ptr<gdl::Session> session;
    std::optional<std::string> error;  // the message of the first error
    std::size_t warnings = 0;
};

gdl::LoadOptions options() {
    gdl::LoadOptions o;
    o.images = &gdl::osg_image_reader();
    return o;
}

// Loads `libs`, then either the file or `text` under the file's name.
Loaded load(const std::string& path, const std::vector<std::string>& libs,
            const std::string* text = nullptr) {
    Loaded r;
    r.session = std::make_unique<gdl::Session>(options());
    try {
        for (const std::string& l : libs) r.session->load(l);
        if (text)
            r.session->load_text(*text, path, fs::path(path).parent_path().string());
        else
            r.session->load(path);
    } catch (const gdl::ParseError& e) {
        r.error = e.message();
    } catch (const gdl::Error& e) {
        r.error = e.what();
    }
    r.warnings = r.session->diagnostics().warning_count();
    return r;
}

}  // namespace

TEST_CASE("every .gdl file in the repository survives parse -> print -> parse", "[roundtrip]") {
    const std::vector<std::string> files = repository_gdl_files();
    REQUIRE(files.size() > 100);
    std::size_t same_model = 0, same_error = 0, syntax_errors = 0;

    for (const std::string& path : files) {
        INFO("file " << path);
        std::string printed;
        try {
            printed = gdl::format_gdl_file(path);
        } catch (const gdl::ParseError& e) {
            // The printer checks syntax only; the parser must find the same.
            const Loaded original = load(path, {});
            REQUIRE(original.error);
            CHECK(*original.error == e.message());
            ++syntax_errors;
            continue;
        } catch (const gdl::Error&) {
            ++syntax_errors;  // unreadable (a device, a directory): nothing to print
            continue;
        }

        // The canonical form is a fixed point.
        CHECK(gdl::format_gdl(printed, path) == printed);

        // The first choice of libraries under which the original loads.
        std::optional<Loaded> original;
        std::vector<std::string> libs;
        for (const auto& choice : library_choices(path)) {
            Loaded l = load(path, choice);
            if (!l.error) {
                original = std::move(l);
                libs = choice;
                break;
            }
            if (!original) original = std::move(l);  // keep the error without libraries
        }
        const Loaded again = load(path, libs, &printed);
        if (original->error) {
            INFO("original error: " << *original->error);
            REQUIRE(again.error);
            CHECK(*again.error == *original->error);
            ++same_error;
            continue;
        }
        INFO("libraries: " << libs.size());
        if (again.error) FAIL("the printed form fails: " << *again.error << "\n" << printed);
        CHECK(gdl::compare_scenes(original->session->scene(), again.session->scene()) == "");
        CHECK(again.warnings == original->warnings);
        ++same_model;
    }
    INFO(same_model << " same model, " << same_error << " same error, " << syntax_errors
                    << " syntax errors");
    CHECK(same_model >= 60);
    CHECK(same_model + same_error + syntax_errors == files.size());
}
