// gdl::run_tool (gdl/exit_code.hpp, gdl/command_line.hpp): each kind of
// exception a program's work can throw gives its code and its message. The
// exceptions are the real ones, thrown by the libraries on real bad input.
#include "gdl/assembly.hpp"
#include "gdl/command_line.hpp"
#include "gdl/load_model.hpp"
#include "gdl/output_file.hpp"
#include "gdl/session.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <stdexcept>

namespace {

struct Ran {
    int code = -1;
    std::string err;
};

Ran run_work(const std::function<gdl::ExitCode()>& work) {
    std::ostringstream err;
    Ran r;
    r.code = gdl::run_tool("tool", work, err);
    r.err = err.str();
    return r;
}

}  // namespace

TEST_CASE("run_tool returns the work's own exit code", "[plumbing][exit]") {
    for (gdl::ExitCode c :
         {gdl::ExitCode::Ok, gdl::ExitCode::Usage, gdl::ExitCode::BadInput,
          gdl::ExitCode::OutputFailed, gdl::ExitCode::Internal, gdl::ExitCode::NotCanonical}) {
        const Ran r = run_work([c] { return c; });
        CHECK(r.code == int(c));
        CHECK(r.err.empty());
    }
    // The numbers the README's table documents.
    CHECK(int(gdl::ExitCode::Ok) == 0);
    CHECK(int(gdl::ExitCode::Usage) == 1);
    CHECK(int(gdl::ExitCode::BadInput) == 2);
    CHECK(int(gdl::ExitCode::OutputFailed) == 3);
    CHECK(int(gdl::ExitCode::Internal) == 4);
    CHECK(int(gdl::ExitCode::NotCanonical) == 5);
}

TEST_CASE("a ParseError exits 2 with its diagnostic, source line and caret", "[plumbing][exit]") {
    const Ran r = run_work([] {
        gdl::Session s;
        s.load_text("polygon 3  0 0 0\n\t  1 0 0  0 x 0\n", "bad.gdl");
        return gdl::ExitCode::Ok;
    });
    CHECK(r.code == 2);
    CHECK(r.err ==
          "bad.gdl:2:13: error: expected a number (vertex 3 of 3 of the polygon), found 'x'\n"
          "  \t  1 0 0  0 x 0\n"
          "  \t           ^\n");
}

TEST_CASE("an OutputError exits 3 as 'TOOL: error: ...'", "[plumbing][exit]") {
    const Ran r = run_work([] {
        gdl::OutputSet out;
        out.add("/nonexistent-directory/out.glb");
        return gdl::ExitCode::Ok;
    });
    CHECK(r.code == 3);
    CHECK(
        r.err ==
        "tool: error: cannot write '/nonexistent-directory/out.glb': No such file or directory\n");
}

TEST_CASE("a UsageError exits 1 as 'TOOL: error: ...'", "[plumbing][exit]") {
    const Ran r = run_work([] {
        gdl::Diagnostics d;
        gdl::load_models({"models/aquarobot/aquarobot.assembly", "models/terrain/pond.gdl"}, {}, d);
        return gdl::ExitCode::Ok;
    });
    CHECK(r.code == 1);
    CHECK(r.err == "tool: error: an .assembly file is loaded on its own (it is a whole scene)\n");
}

TEST_CASE("another gdl::Error (an input that cannot be read) exits 2", "[plumbing][exit]") {
    const Ran r = run_work([] {
        gdl::read_assembly("tests/no_such.assembly");
        return gdl::ExitCode::Ok;
    });
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::StartsWith(
                          "tool: error: cannot open assembly file 'tests/no_such.assembly'"));
}

TEST_CASE("anything else is a bug: exit 4, 'TOOL: internal error: ...'", "[plumbing][exit]") {
    const Ran logic =
        run_work([]() -> gdl::ExitCode { throw std::logic_error("a broken invariant"); });
    CHECK(logic.code == 4);
    CHECK(logic.err == "tool: internal error: a broken invariant\n");
    const Ran vec = run_work([] {
        return gdl::ExitCode(std::vector<int>{}.at(3));  // std::out_of_range from the library
    });
    CHECK(vec.code == 4);
    CHECK_THAT(vec.err, Catch::StartsWith("tool: internal error: "));
    const Ran other = run_work([]() -> gdl::ExitCode { throw 42; });
    CHECK(other.code == 4);
    CHECK(other.err == "tool: internal error: an exception that is not a std::exception\n");
}

TEST_CASE("the CLI11 form: --help is 0, a bad option is 1, and neither runs the work",
          "[plumbing][exit]") {
    auto run_cli = [](std::vector<std::string> args, bool& ran) {
        CLI::App app{"test tool"};
        int n = 0;
        app.add_option("-n", n)->check(CLI::PositiveNumber);
        app.callback([&] {
            if (n == 7) throw CLI::ValidationError("seven is refused");
        });
        std::vector<char*> argv{const_cast<char*>("tool")};
        for (auto& a : args) argv.push_back(a.data());
        ran = false;
        return gdl::run_tool("tool", app, int(argv.size()), argv.data(), [&] {
            ran = true;
            return n == 3 ? gdl::ExitCode::NotCanonical : gdl::ExitCode::Ok;
        });
    };
    bool ran = false;
    CHECK(run_cli({"--help"}, ran) == 0);
    CHECK_FALSE(ran);
    CHECK(run_cli({"--no-such-option"}, ran) == 1);
    CHECK_FALSE(ran);
    CHECK(run_cli({"-n", "-2"}, ran) == 1);
    CHECK_FALSE(ran);
    CHECK(run_cli({"-n", "7"}, ran) == 1);  // an app callback's ParseError
    CHECK_FALSE(ran);
    CHECK(run_cli({"-n", "3"}, ran) == 5);
    CHECK(ran);
}
