// Batch mode of gdl::convert: directories and several files into an output
// directory, each file through convert_file.
#pragma once

#include "gdl/convert.hpp"

namespace gdl {

// BadInput if any input failed (or a named input does not exist), else
// OutputFailed if any output did, else Ok. Prints each file's messages
// whole, then a summary, to standard error.
ExitCode convert_batch(const Settings& settings, OutputFormat format);

}  // namespace gdl
