// A model file as one Scene, whichever kind it is: an NPSGDL2 model or an
// articulated assembly. The one entry point for programs that open "a model"
// (gdlinfo, gdl2gltf, the viewer), so none repeats the dispatch.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"
#include "gdl/session.hpp"

#include <string>
#include <vector>

namespace gdl {

// Loads `path`:
// - an .assembly file (is_assembly_path, docs/assembly.md): in its rest
//   posture, at its most detailed level, into one scene whose node tree is
//   its frame tree. It names its own libraries: `libraries` are not loaded.
// - any other file: NPSGDL2, loaded as a new root after `libraries` (each
//   loaded first, like the 1994 simulation's materials.gdl and textures.gdl)
//   in one gdl::Session.
// Every warning goes to `diagnostics` (through its on_report as it is made,
// for an NPSGDL2 file; for an assembly once its parts are loaded). Throws
// ParseError (file:line:col) for an error in any file it reads, gdl::Error
// when the assembly file cannot be opened.
Scene load_model(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics,
                 const std::vector<std::string>& libraries = {});

// load_model for a writer that leaves flat facets' normals out (glTF): an
// NPSGDL2 file whose primitives are all triangles is loaded in the compact
// form (LoadOptions::compact_triangles: a third of the memory, a fraction of
// the lowering); any other file as load_model loads it, after a compact
// attempt given up at its first other primitive. The same diagnostics as
// load_model, each once, but passed on when the load ends (those of an
// attempt given up are dropped), and the same exceptions.
Scene load_model_compact(const std::string& path, const LoadOptions& options,
                         Diagnostics& diagnostics, const std::vector<std::string>& libraries = {});

// Several NPSGDL2 files loaded in one session after `libraries`, each a root
// of the scene (gdlinfo a.gdl b.gdl); or one path alone, as load_model.
// Throws UsageError (gdl/exit_code.hpp) when an .assembly file is one of
// several paths: it is a whole scene of its own.
Scene load_models(const std::vector<std::string>& paths, const LoadOptions& options,
                  Diagnostics& diagnostics, const std::vector<std::string>& libraries = {});

}  // namespace gdl
