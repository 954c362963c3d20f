// The NPSGDL2 abstract syntax tree: one node type per command of the format
// reference (../shared/NPSGDL2.md). Nodes derive from x3::position_tagged;
// their id_first/id_last hold byte offsets into the source (see
// error_handler.hpp: a position cache would grow with the whole input).
#pragma once

#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>

#include <array>
#include <cstdint>
#include <boost/container/small_vector.hpp>
#include <boost/optional.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace gdl::ast {

namespace x3 = boost::spirit::x3;

struct Tagged : x3::position_tagged {
    std::size_t offset() const { return std::size_t(id_first); }
};

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

struct Name : Tagged {
    std::string text;
};

struct FileName : Tagged {
    std::string text;
    bool quoted = false;
};

struct Count : Tagged {
    std::uint32_t value = 0;
};

enum class Axis : char { X = 'x', Y = 'y', Z = 'z' };

struct PushMatrix : Tagged {};
struct PopMatrix : Tagged {};
struct LocalMatrix : Tagged {};
struct Translate : Tagged {
    double x = 0, y = 0, z = 0;
};
struct Scale : Tagged {
    double x = 1, y = 1, z = 1;
};
struct Rotate : Tagged {
    double angle = 0;
    Axis axis = Axis::X;
};
struct LoadMatrix : Tagged {
    std::vector<double> m;
};  // 16, row by row

struct SetColor : Tagged {
    double r = 0, g = 0, b = 0;
    boost::optional<double> alpha;
};

enum class MaterialKey { Emission, Ambient, Diffuse, Specular, Shininess, Alpha };
struct MaterialProp : Tagged {
    MaterialKey key = MaterialKey::Emission;
    std::vector<double> values;  // 3 for colours, 1 for shininess and alpha
};
struct DefMaterial : Tagged {
    Name name;
    std::vector<MaterialProp> props;
};
struct SetMaterial : Tagged {
    Name name;
};

enum class TextureKey { MinFilter, MagFilter, Wrap, WrapS, WrapT };
struct TextureProp : Tagged {
    TextureKey key = TextureKey::MinFilter;
    std::string value;  // lower-cased: point, bilinear, trilinear, repeat, clamp
};
struct DefTexture : Tagged {
    Name name;
    FileName file;
    std::vector<TextureProp> props;
};
struct SetTexture : Tagged {
    Name name;
};  // "off" turns texturing off

struct DefTexEnv : Tagged {
    Name name;
    std::string mode;           // modulate | decal | blend
    std::vector<double> color;  // empty, or R G B A
};
struct SetTexEnv : Tagged {
    Name name;
};

enum class TexGenKind { Linear, Contour, SphereMap, Off };
struct TexGen : Tagged {
    TexGenKind kind = TexGenKind::Off;
    std::vector<double> planes;  // 8 numbers for linear and contour
};

enum class PrimitiveKind { Polygon, TMesh, QStrip, Line, ClosedLine };

}  // namespace gdl::ast
namespace gdl {
enum class PrimitiveKind;              // gdl/scene.hpp: the same kinds, in the same order
const char* to_string(PrimitiveKind);  // their keywords
}  // namespace gdl
namespace gdl::ast {
// The keyword of a primitive kind, as written in a file.
inline const char* kind_word(PrimitiveKind k) {
    return to_string(static_cast<gdl::PrimitiveKind>(k));
}
struct Primitive : Tagged {
    // User-provided, so that value-initialization (X3 makes each attribute
    // as `Primitive()`) runs the member initializers only, without first
    // zeroing the in-place vertex storage: it is read into anyway.
    Primitive() {}
    PrimitiveKind kind = PrimitiveKind::Polygon;
    Count count;
    std::optional<Vec3> normal;
    bool vertex_normals = false;
    bool texcoords = false;
    bool colors = false;
    // count * stride numbers, vertex by vertex. Held in place up to a quad
    // with normals (or a triangle with normals and texcoords): a model of
    // millions of small polygons then reads without an allocation for each.
    boost::container::small_vector<double, 24> data;
    std::vector<std::uint32_t> swaps;  // tmesh: a swap stood before vertex i
    // Where it starts, counted by the reader (0: not counted). On a large
    // file the reader has its own thread, and counting the lines there
    // takes a scan of the whole text off the thread that lowers.
    std::uint32_t line = 0, column = 0;
    std::uint32_t stride() const {
        return 3 + (vertex_normals ? 3 : 0) + (texcoords ? 2 : 0) + (colors ? 4 : 0);
    }
};

struct LoadUnit : Tagged {
    FileName file;
};
struct Bounds : Tagged {
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
};
struct Origin : Tagged {
    double x = 0, y = 0, z = 0;
};

enum class LightKey { LColor, Position, SpotDirection, SpotLight };
struct LightProp : Tagged {
    LightKey key = LightKey::LColor;
    std::vector<double> values;
};
struct DefLight : Tagged {
    Name name;
    std::vector<LightProp> props;
};
struct SetLight : Tagged {
    Name name;
};

enum class LModelKey { Ambient, LocalViewer, TwoSide, Attenuation };
struct LModelProp : Tagged {
    LModelKey key = LModelKey::Ambient;
    std::vector<double> values;
};
struct DefLModel : Tagged {
    Name name;
    std::vector<LModelProp> props;
};
struct SetLModel : Tagged {
    Name name;
};

struct BeginDecal : Tagged {};
struct EndDecal : Tagged {};

using Command = std::variant<Primitive, PushMatrix, PopMatrix, LocalMatrix, Translate, Scale,
                             Rotate, LoadMatrix, SetColor, DefMaterial, SetMaterial, DefTexture,
                             SetTexture, DefTexEnv, SetTexEnv, TexGen, LoadUnit, Bounds, Origin,
                             DefLight, SetLight, DefLModel, SetLModel, BeginDecal, EndDecal>;

}  // namespace gdl::ast
