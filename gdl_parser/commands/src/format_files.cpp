// gdlfmt's work (gdl/commands.hpp).
#include "gdl/commands.hpp"

#include "gdl/output_file.hpp"
#include "gdl/printer.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

namespace gdl {
namespace {

std::string read_all(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

ExitCode worse(ExitCode a, ExitCode b) { return int(a) >= int(b) ? a : b; }

}  // namespace

ExitCode format_files(const FormatSettings& s) {
    ExitCode status = ExitCode::Ok;
    for (const auto& path : s.inputs) {
        std::string formatted;
        try {
            formatted = format_gdl_file(path);
        } catch (const ParseError& e) {
            std::cerr << e.what() << "\n";
            status = worse(status, ExitCode::BadInput);
            continue;
        } catch (const Error& e) {
            std::cerr << "gdlfmt: error: " << e.what() << "\n";
            status = worse(status, ExitCode::BadInput);
            continue;
        }
        if (s.check) {
            if (read_all(path) != formatted) {
                std::cout << path << ": not canonically formatted\n";
                status = worse(status, ExitCode::NotCanonical);
            }
        } else if (s.in_place) {
            if (read_all(path) == formatted) continue;
            try {
                OutputSet out;
                out.add(path).write(formatted);
                out.commit();
            } catch (const OutputError& e) {
                std::cerr << "gdlfmt: error: " << e.what() << "\n";
                status = worse(status, ExitCode::OutputFailed);
            }
        } else {
            std::cout << formatted;
        }
    }
    return status;
}

}  // namespace gdl
