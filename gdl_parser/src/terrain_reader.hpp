// terrain_reader: a file of nothing but triangles, each `polygon 3`, or of
// nothing but quads, each `polygon 4`, with normals (the polygon's `normal`
// or each vertex's), texture coordinates and colours each in every one or
// in none (the 1990s terrain file, or a measured one), after a header of
// state commands (materials, colours, textures, lights, a texgen), read
// straight into the compact form's node arrays (LoadOptions::
// compact_triangles) on every core, without the commands and the lowering
// thread in between. Anything else gives up: the file is then read the
// general way, which makes the same arrays or says what is wrong.
#pragma once

#include "ast.hpp"
#include "matrix_stack.hpp"
#include "source.hpp"

#include "gdl/scene.hpp"

#include <vector>

namespace gdl::detail {

// The commands before a terrain's first polygon, into `header`, and where
// that polygon starts, into `from`. False when one of them is other than
// state the compact form keeps (a colour, a material or texture, defined
// or set, a texture environment, a texgen, a light or lighting model: not
// a matrix, a unit or a decal), when there are more than 256, at a syntax
// error (the general reading reports it), or when no polygon follows.
bool read_terrain_header(const SourceText& src, std::vector<ast::Command>& header,
                         const char*& from);

// What every polygon of a terrain has, the same for all of them.
struct TerrainLayout {
    std::uint32_t vertices = 3;  // 3 or 4
    bool normals = false;        // the polygon's `normal` or each vertex's
    bool texcoords = false;      // given (`texcoords`) or made by the texgen
    bool colors = false;         // given (`colors`)
    // A colour's alpha below 1 at a vertex: the export draws each such
    // polygon with a blending material, and the others with an opaque one.
    bool translucent = false;
    // What lowering the commands one by one in the compact form
    // (lower_compact_triangle) also holds, outside a texgen.
    bool plain_triangles() const { return vertices == 3 && !texcoords && !colors; }
    bool operator==(const TerrainLayout& o) const {
        return vertices == o.vertices && normals == o.normals && texcoords == o.texcoords &&
               colors == o.colors && translucent == o.translucent;
    }
};

// Appends every polygon's vertices, from `from` on, to `node`'s arrays: its
// positions placed by `m`, its normals placed by `nm`, its texture
// coordinates (those that texgen `gen` makes when it is not null, else
// those given) and its colours, as the compact lowering
// (compact_triangle, compact_quad) would; `first` is where the first
// polygon starts, `layout` what the polygons have. False, with what was
// appended left for the caller to drop, for a text that is not such a
// terrain (polygons of different layouts among them), has no polygon, or
// has a polygon that lowering reports (a syntax error, a value beyond
// float, zero area, a warning) or does not make a convex quad's strip.
// A quad the lowering warns is not planar (not_planar_warning) goes to
// `off_plane`, in file order. When such a quad has no normals, every
// vertex gets its quad's face normal, as the general path gives it.
struct OffPlane {
    std::size_t offset;  // the polygon's
    double off;          // how far a vertex lies off its plane
};
// `unholdable`, when it gives up: lowering the commands one by one in the
// compact form would give up too, for a primitive or polygons it never
// holds (quads, texture coordinates, colours) that the reader found. A
// guess: true only costs a file the general reading (the same output), and
// false a reading of the commands that gives up later.
bool read_terrain(SourceText& src, const char* from, const RowMat4& m, const Eigen::Matrix3d& nm,
                  const TexGen* gen, Node& node, std::size_t& first, TerrainLayout& layout,
                  std::vector<OffPlane>& off_plane, bool& unholdable);

}  // namespace gdl::detail
