// Loading NPSGDL2 files into a Scene.
//
// A Session is one loading session in the sense of the format reference
// (../shared/NPSGDL2.md §4): definitions (materials, textures, texture
// environments, lights, light models) are global to it, so library files
// loaded first serve the models loaded after them.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/image.hpp"
#include "gdl/scene.hpp"

#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace gdl {

struct LoadOptions {
    // Searched, in order, for relative `loadunit` and texture names that are
    // not found beside the file that names them.
    std::vector<std::string> include_dirs;
    // Decodes texture images at `deftexture`. Null: images are only checked
    // to exist and be readable.
    const ImageReader* images = nullptr;
    // Limits against hostile input.
    std::size_t max_file_bytes = (std::size_t(1) << 31) - 1;  // one file (offsets are 32-bit)
    std::size_t max_total_bytes = std::size_t(1) << 32;       // everything one session reads
    int max_include_depth = 32;
    // The compact form of a terrain's triangles, for a writer that leaves
    // flat facets' normals out (glTF): each run of `polygon 3` of one state
    // is one Primitive whose indices are implied (Primitive::indices_implied),
    // and a node of flat facets stores no normals (Node::normals stays
    // empty; a node of given normals stores them all). The node arrays are
    // then a third of their size. Any other primitive, a decal, or a
    // triangle with normals given in a node of flat ones (or the reverse)
    // throws CompactFormUnsupported: load_model_compact then loads the file
    // the general way. A file of nothing but `polygon 3`, or of nothing but
    // convex `polygon 4` (their triangles then listed in Node::indices), is
    // read directly (the terrain reader).
    bool compact_triangles = false;
    // With compact_triangles: called with a loaded file's name (not an
    // include's) when the terrain reader has read it whole, before the
    // warnings it makes are reported (load_model_compact then stops holding
    // them back: nothing in that file can give the compact form up).
    std::function<void(const std::string& file)> on_terrain_read;
};

// Thrown by a session with LoadOptions::compact_triangles at a primitive the
// compact form does not hold.
struct CompactFormUnsupported : std::exception {
    const char* what() const noexcept override {
        return "a primitive the compact form of the scene does not hold";
    }
};

class Session {
public:
    explicit Session(LoadOptions options = {});
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Loads a file as a new root node; returns its index in scene().nodes.
    // Throws ParseError for any error in it or in what it includes, with the
    // file, line and column; warnings go to diagnostics(). After an error the
    // session's scene is unchanged by the failed file... except definitions
    // it made before the error (do not reuse a session after an error).
    std::uint32_t load(const std::string& path);
    // Loads text held in memory, named `name` in diagnostics; relative names
    // resolve against `base_dir` (default: the working directory).
    std::uint32_t load_text(std::string_view text, const std::string& name,
                            const std::string& base_dir = ".");

    Scene& scene();
    const Scene& scene() const;
    Diagnostics& diagnostics();
    const LoadOptions& options() const;

    struct Impl;

private:
    Impl* impl_;
};

// Convenience: a session over `libraries` (each loaded first, like the 1994
// simulation's materials.gdl and textures.gdl), then `path`.
Scene load_scene(const std::string& path, const std::vector<std::string>& libraries = {},
                 LoadOptions options = {}, Diagnostics* diagnostics = nullptr);

}  // namespace gdl
