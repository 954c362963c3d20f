#include "source_unit.hpp"

#include "gdl/assembly.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/length_unit.hpp"

#include <filesystem>
#include <fstream>

namespace gdl {

std::string declared_unit(const std::string& input) {
    if (is_assembly_path(input)) return read_assembly(input).units;
    namespace fs = std::filesystem;
    std::error_code ec;
    for (fs::path dir = fs::absolute(input, ec).parent_path(); !dir.empty();
         dir = dir.parent_path()) {
        const fs::path file = dir / "gdl-unit";
        if (fs::is_regular_file(file, ec)) {
            // The first word; '#' starts a comment.
            std::ifstream in(file);
            std::string line, word;
            int number = 0;
            while (std::getline(in, line)) {
                ++number;
                const auto at = line.find_first_not_of(" \t\r");
                if (at == std::string::npos || line[at] == '#') continue;
                word = line.substr(at, line.find_first_of(" \t\r#", at) - at);
                if (metres_per_unit(word)) return word;
                throw Error(file.string() + ":" + std::to_string(number) + ":" +
                            std::to_string(at + 1) + ": expected a length unit (" +
                            known_length_units() + "), found '" + word + "'");
            }
            throw Error(file.string() + ": names no length unit (" + known_length_units() + ")");
        }
        if (dir == dir.root_path()) break;
    }
    return "";
}

}  // namespace gdl
