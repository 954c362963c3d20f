// Shared libraries the programs load only when a job needs them.
//
// OpenSceneGraph and assimp take milliseconds to start (their libraries'
// relocations and static constructors), more than gdl2gltf takes to convert a
// small model. The code that uses them is built as a module, loaded the first
// time a texture is decoded or an assimp format is written.
#pragma once

#include "gdl/diagnostics.hpp"

#include <string>

namespace gdl {

// The address of `symbol` in the module file `name` (for example
// "libgdl_osg_images.so"), loading the module on first use and keeping it
// loaded. The module is looked for in gdl::module_directories()
// (gdl/install_paths.hpp): beside the program or library this code is linked
// into, then the build's or the install's modules. Thread-safe. Throws
// gdl::Error naming the module and why it would not load, place by place.
void* runtime_module_symbol(const std::string& name, const char* symbol);

// The same, as the function type `Function`; a module that will not load is
// thrown as `Failure` (a gdl::Error) with `context` before the reason, so the
// message says which job needed it ("cannot read image 'x.rgb': ...").
template <class Function, class Failure = Error>
Function runtime_module_function(const std::string& name, const char* symbol,
                                 const std::string& context) {
    try {
        return reinterpret_cast<Function>(runtime_module_symbol(name, symbol));
    } catch (const Error& e) {
        throw Failure(context + ": " + e.what());
    }
}

}  // namespace gdl
