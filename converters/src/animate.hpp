// gdl2gltf --animate: a posture file recorded as an animated glTF of the
// assembly (docs/recording.md).
#pragma once

#include "gdl/convert.hpp"

namespace gdl {

ExitCode record_animation(const Settings& settings);

}  // namespace gdl
