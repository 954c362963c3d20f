// One file's conversion, shared by the single-file and the batch paths.
#pragma once

#include "gdl/convert.hpp"

#include <functional>
#include <string>

namespace gdl {

enum class Outcome { Converted, NoGeometry, InputFailed, OutputFailed };

struct FileReport {
    Outcome outcome = Outcome::Converted;
    std::size_t triangles = 0;
    std::size_t warnings = 0;
};

// Loads `input` (after the settings' libraries), flattens and writes it to
// `output`. Every diagnostic, warning or error, goes to `print` as a whole
// compiler-style message. Never throws for bad input or failed output; the
// outcome says what happened. `write_empty`: write a file even when the
// model has no geometry (single-file mode), or report NoGeometry (batch).
FileReport convert_file(const Settings& settings, const std::string& input,
                        const std::string& output, OutputFormat format, bool write_empty,
                        const std::function<void(const std::string&)>& print);

// Batch mode: directories and several files into an output directory.
int convert_batch(const Settings& settings, OutputFormat format);

// --animate: a posture file recorded as an animated glTF of the assembly.
int record_animation(const Settings& settings);

}  // namespace gdl
