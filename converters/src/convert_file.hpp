// One file's conversion, the unit of work of the single-file and the batch
// paths (convert.cpp and batch.cpp both call it; it calls neither).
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

// Loads `input` (gdl::load_model: after the settings' libraries, or an
// assembly), flattens and writes it to `output`. Every diagnostic, warning or
// error, goes to `print` as a whole compiler-style message. Never throws for
// bad input or failed output; the outcome says what happened. `write_empty`:
// write a file even when the model has no geometry (single-file mode), or
// report NoGeometry (batch).
FileReport convert_file(const Settings& settings, const std::string& input,
                        const std::string& output, OutputFormat format, bool write_empty,
                        const std::function<void(const std::string&)>& print);

// "gdl2gltf: error: MESSAGE".
std::string tool_error(const std::string& message);

}  // namespace gdl
