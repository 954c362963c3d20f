// Diagnostics (issue 2): every error and warning the reference names, as a
// compiler prints it: `path:line:col: error: message`, the source line, a
// caret. Golden files: tests/data/warnings/NAME.gdl must load with exactly
// the warnings listed in NAME.expected, one per line. The golden errors are
// the bad-input corpus, tests/bad/ (every diagnostic pinned in expected.txt,
// checked by tests/bad/bad_inputs_test.cpp).
#include "support.hpp"

#include <algorithm>
#include <filesystem>

using namespace gdltest;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

// The golden cases of a directory, by name, in a stable order.
std::vector<std::string> cases_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".expected") out.push_back(e.path().stem().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("every golden warning file loads with exactly its expected warnings", "[diagnostics]") {
    const auto names = cases_in("tests/data/warnings");
    REQUIRE(names.size() >= 4);
    for (const auto& name : names) {
        DYNAMIC_SECTION(name) {
            auto l = load_file("tests/data/warnings/" + name + ".gdl");
            std::vector<std::string> got;
            for (const auto& d : l.warnings()) got.push_back(first_line(gdl::format(d)));
            CHECK(got == lines_of(read_file("tests/data/warnings/" + name + ".expected")));
        }
    }
}

TEST_CASE("an error prints as path:line:col, the source line and a caret under the column",
          "[diagnostics]") {
    auto e = error_in("polygon 3  0 0 0\n\t  1 0 0  0 x 0\n");
    CHECK(e.file() == "test.gdl");
    CHECK(e.line() == 2);
    CHECK(e.column() == 13);
    CHECK(std::string(e.what()) ==
          "test.gdl:2:13: error: expected a number (vertex 3 of 3 of the polygon), found 'x'\n"
          "  \t  1 0 0  0 x 0\n"
          "  \t           ^");
    CHECK(e.diagnostic().severity == gdl::Severity::Error);
    CHECK(e.diagnostic().source_line == "\t  1 0 0  0 x 0");
}

TEST_CASE("a warning prints in the same shape and does not stop loading", "[diagnostics]") {
    auto l = load("pushmatrix\npolygon 3  0 0 0  1 0 0  0 1 0\n");
    const auto w = l.warnings();
    REQUIRE(w.size() == 1);
    const auto& d = w[0];
    CHECK(d.severity == gdl::Severity::Warning);
    CHECK(gdl::format(d) ==
          "test.gdl:1:1: warning: file ends with 1 matrix level(s) still pushed; this pushmatrix "
          "is never popped\n  pushmatrix\n  ^");
    CHECK(l.session->diagnostics().warning_count() == 1);
    CHECK(l.node().primitives.size() == 1);
}

TEST_CASE("warnings are reported as they are made", "[diagnostics]") {
    gdl::Session s;
    std::vector<std::uint32_t> lines;
    s.diagnostics().on_report = [&](const gdl::Diagnostic& d) { lines.push_back(d.line); };
    s.load_text("defmaterial m defend\ndefmaterial m defend\npolygon 4 0 0 0 1 0 0 1 1 1 0 1 0\n",
                "w.gdl");
    CHECK(lines == std::vector<std::uint32_t>{2, 3});
}

TEST_CASE("an error in a unit names the unit's file, not the includer's", "[diagnostics]") {
    auto e = error_in("\n\nloadunit tests/bad/nan_in_vertex.gdl\n");
    CHECK(e.file() == "tests/bad/nan_in_vertex.gdl");
    CHECK(e.line() == 4);
    CHECK(e.column() == 5);
}

TEST_CASE("an error about a whole file has no line", "[diagnostics]") {
    auto e = error_in_file("tests/bad/absent.gdl");
    CHECK(e.line() == 0);
    CHECK(first_line(e.what()).rfind("tests/bad/absent.gdl: error: cannot open", 0) == 0);
}

TEST_CASE("a long line is shown as a window around the column", "[diagnostics]") {
    std::string text = "polygon 67";  // 201 numbers: the 201st is the word
    for (int i = 0; i < 200; ++i) text += " 0";
    text += " oops\n";
    auto e = error_in(text);
    CHECK(e.line() == 1);
    CHECK(e.column() == 10 + 2 * 200 + 2);
    const auto& d = e.diagnostic();
    CHECK(d.source_line.size() <= 160);
    CHECK(d.source_line.substr(d.caret - 1, 4) == "oops");
}
