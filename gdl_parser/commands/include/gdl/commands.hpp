// The work of the parser's programs, gdlinfo and gdlfmt: each main reads its
// options into these settings and calls one function through gdl::run_tool.
// Both print to standard output and standard error as the programs do.
#pragma once

#include "gdl/exit_code.hpp"
#include "gdl/image.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace gdl {

struct InfoSettings {
    std::vector<std::string> inputs;     // NPSGDL2 files (one session), or one .assembly
    std::vector<std::string> libraries;  // loaded before the inputs (not with an assembly)
    std::vector<std::string> include_dirs;
    const ImageReader* images = nullptr;  // decodes textures (gdlinfo: gdl_imageio's)
    bool json = false;
    bool werror = false;
    std::size_t max_warnings = 20;  // printed; 0: all (all are counted)
};

// gdlinfo: loads the inputs (gdl::load_models) and prints gdl::summarize's
// report, as text or JSON, to standard output; warnings go to standard error
// as they come. BadInput when --werror meets a warning. Throws ParseError
// for an error in an input and UsageError for an assembly given with other
// inputs or libraries (run_tool prints and maps both).
ExitCode print_info(const InfoSettings& settings);

struct FormatSettings {
    std::vector<std::string> inputs;
    bool in_place = false;  // rewrite each file that is not canonical (atomically)
    bool check = false;     // only list the files that are not canonical
};

// gdlfmt: formats each input canonically (gdl::format_gdl_file) to standard
// output, or in place through gdl::OutputSet, or (check) lists on standard
// output each file that is not canonical. Goes on past a file that fails;
// returns the highest code met: NotCanonical, OutputFailed (a file could not
// be rewritten), BadInput (a file could not be read or has an error), Ok.
ExitCode format_files(const FormatSettings& settings);

}  // namespace gdl
