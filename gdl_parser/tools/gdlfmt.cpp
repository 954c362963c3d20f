// gdlfmt: formats NPSGDL2 files canonically (see gdl/printer.hpp).
#include "gdl/diagnostics.hpp"
#include "gdl/printer.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace {

struct Settings {
    std::vector<std::string> inputs;
    bool in_place = false;
    bool check = false;
};

std::string read_all(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// Replaces `path` atomically: the text goes to a temporary beside it first.
bool write_atomically(const std::string& path, const std::string& text) {
    std::string tmp = path + ".gdlfmt-tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) {
            std::remove(tmp.c_str());
            return false;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

int run(const Settings& s) {
    int status = 0;
    for (const auto& path : s.inputs) {
        std::string formatted;
        try {
            formatted = gdl::format_gdl_file(path);
        } catch (const gdl::ParseError& e) {
            std::cerr << e.what() << "\n";
            status = std::max(status, 2);
            continue;
        } catch (const gdl::Error& e) {
            std::cerr << "gdlfmt: error: " << e.what() << "\n";
            status = std::max(status, 2);
            continue;
        }
        if (s.check) {
            if (read_all(path) != formatted) {
                std::cout << path << ": not canonically formatted\n";
                status = std::max(status, 4);
            }
        } else if (s.in_place) {
            if (read_all(path) != formatted && !write_atomically(path, formatted)) {
                std::cerr << "gdlfmt: error: cannot write '" << path << "'\n";
                status = std::max(status, 3);
            }
        } else {
            std::cout << formatted;
        }
    }
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    Settings s;
    CLI::App app{"gdlfmt: format NPSGDL2 files canonically (lower-case keywords, one command\n"
                 "and one vertex per line, indentation by matrix stack depth, exact numbers;\n"
                 "comments kept). Prints to standard output unless -i or --check.\n\n"
                 "Exit status: 0 success, 1 usage error, 2 syntax error in an input,\n"
                 "3 a file could not be written, 4 --check found a file not formatted."};
    app.add_option("files", s.inputs, "NPSGDL2 files")->required();
    app.add_flag("-i,--in-place", s.in_place, "rewrite the files in place (atomically)");
    app.add_flag("--check", s.check, "only report files that are not canonically formatted");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    try {
        return run(s);
    } catch (const std::exception& e) {
        std::cerr << "gdlfmt: error: " << e.what() << "\n";
        return 2;
    }
}
