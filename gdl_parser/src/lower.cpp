#include "lower.hpp"

#include "gdl/huge_pages.hpp"

#include "tokens.hpp"

#include <algorithm>
#include <cmath>

namespace gdl::detail {

namespace {
std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
const char* material_key_word(ast::MaterialKey k) {
    static const char* words[] = {"emission", "ambient",   "diffuse",
                                  "specular", "shininess", "alpha"};
    return words[int(k)];
}
Vec3f vec3f(const std::vector<double>& v) { return {float(v[0]), float(v[1]), float(v[2])}; }
bool is_off(const std::string& name) {
    const char* p = name.c_str();
    return parser::keyword_parser::match(p, name.c_str() + name.size(), "off") &&
           p == name.c_str() + name.size();
}
// A file name in a message: control bytes (a NUL would end what()) as \xNN.
std::string shown(const std::string& name) {
    std::string out;
    for (unsigned char c : name) {
        if (c >= 0x20) {
            out += char(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    return out;
}
}  // namespace

Lowerer::Lowerer(Session::Impl& session, SourceText& src, std::string base_dir, std::uint32_t node,
                 const RowMat4& outer, const CurrentState& state)
    : s_(session), src_(src), base_dir_(std::move(base_dir)), node_(node), state_(state) {
    stack_.set_outer(outer);
    // Room for the vertices a file of this size likely holds (a vertex takes
    // 16 bytes of text or more), so that a large model's arrays do not grow
    // by doubling: every doubling copies them and touches new pages. Untouched
    // capacity is address space only, not memory in use.
    const std::size_t verts = std::min<std::size_t>(src.size() / 16, std::size_t(1) << 26);
    if (verts > 4096) {
        Node& n = s_.scene.nodes[node_];
        n.positions.reserve(verts);
        n.normals.reserve(verts);
        n.indices.reserve(verts);
        n.primitives.reserve(verts / 3);
        // Huge pages for them as glibc.malloc.hugetlb=1 would give (gdl2gltf
        // does not start itself again for it).
        auto advise = [](const auto& v) {
            advise_huge_pages(v.data(), v.capacity() * sizeof(v[0]));
        };
        advise(n.positions);
        advise(n.normals);
        advise(n.indices);
        advise(n.primitives);
    }
}

void Lowerer::operator()(ast::Command& cmd) {
    std::visit([this](auto& c) { lower(c); }, cmd);
}

void Lowerer::error(std::size_t offset, std::string message) const {
    throw ParseError(src_.diagnostic(Severity::Error, offset, std::move(message)));
}

void Lowerer::warning(std::size_t offset, std::string message) const {
    s_.diagnostics.report(src_.diagnostic(Severity::Warning, offset, std::move(message)));
}

std::size_t Lowerer::token_offset(std::size_t offset, int k) const {
    const char* p = src_.begin() + offset;
    const char* end = src_.end();
    for (int i = 0; i < k; ++i) {
        while (p < end && !parser::at_token_end(p, end)) ++p;
        p = parser::skipper_parser::skip(p, end);
    }
    return std::size_t(p - src_.begin());
}

void Lowerer::check_range(const std::vector<double>& v, std::size_t offset, int first_token,
                          double lo, double hi, const char* what) const {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!(v[i] >= lo && v[i] <= hi))
            error(token_offset(offset, first_token + int(i)),
                  std::string(what) + " must lie in " + number_text(lo) + ".." + number_text(hi) +
                      ", found " + number_text(v[i]));
}

int Lowerer::lookup(const std::unordered_map<std::string, int>& table, const ast::Name& name,
                    const char* kind) const {
    auto it = table.find(name.text);
    if (it == table.end())
        error(name.offset(), std::string("undefined ") + kind + " '" + name.text + "'");
    return it->second;
}

template <typename Table>
void Lowerer::define(Table& table, std::unordered_map<std::string, int>& names,
                     const ast::Name& name, const char* kind, typename Table::value_type item) {
    auto [line, col] = src_.line_column(name.offset());
    item.defined_at = {src_.file_index, line, col};
    auto it = names.find(name.text);
    if (it != names.end()) {
        const SourceLoc& old = table[std::size_t(it->second)].defined_at;
        warning(name.offset(), std::string(kind) + " '" + name.text +
                                   "' redefined (first defined at " + s_.scene.files[old.file] +
                                   ":" + std::to_string(old.line) +
                                   "); the new definition replaces it");
    }
    names[name.text] = int(table.size());
    table.push_back(std::move(item));
}

void Lowerer::lower(const ast::PushMatrix& c) {
    if (!stack_.push())
        error(c.offset(), "pushmatrix beyond level 9: the matrix stack holds ten levels (0-9)");
    pushes_.push_back(c.offset());
}

void Lowerer::lower(const ast::PopMatrix& c) {
    if (!stack_.pop()) error(c.offset(), "popmatrix at level 0: nothing was pushed");
    pushes_.pop_back();
}

void Lowerer::lower(const ast::LoadMatrix& c) {
    RowMat4 m;
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) m(r, k) = c.m[std::size_t(4 * r + k)];
    stack_.set_rotate_matrix(m);
}

void Lowerer::lower(const ast::SetColor& c) {
    std::vector<double> v{c.r, c.g, c.b};
    if (c.alpha) v.push_back(*c.alpha);
    check_range(v, c.offset(), 1, 0, 1, "setcolor components");
    const float a = c.alpha ? float(*c.alpha) : 1.f;
    auto key = std::make_tuple(float(c.r), float(c.g), float(c.b), a);
    auto it = s_.setcolor_materials.find(key);
    if (it == s_.setcolor_materials.end()) {
        Material m;
        m.from_setcolor = true;
        m.ambient = m.diffuse = {float(c.r), float(c.g), float(c.b)};
        m.specular = m.emission = Vec3f::Zero();
        m.alpha = a;
        auto [line, col] = src_.line_column(c.offset());
        m.defined_at = {src_.file_index, line, col};
        it = s_.setcolor_materials.emplace(key, int(s_.scene.materials.size())).first;
        s_.scene.materials.push_back(std::move(m));
    }
    state_.material = it->second;
}

void Lowerer::lower(const ast::DefMaterial& c) {
    Material m;
    m.name = c.name.text;
    bool seen[6] = {};
    for (const auto& p : c.props) {
        const char* word = material_key_word(p.key);
        if (seen[int(p.key)])
            error(p.offset(),
                  std::string("'") + word + "' given twice in material '" + m.name + "'");
        seen[int(p.key)] = true;
        switch (p.key) {
        case ast::MaterialKey::Shininess:
            check_range(p.values, p.offset(), 1, 0, 128, "shininess");
            break;
        case ast::MaterialKey::Alpha: check_range(p.values, p.offset(), 1, 0, 1, "alpha"); break;
        default: check_range(p.values, p.offset(), 1, 0, 1, "colour components"); break;
        }
        switch (p.key) {
        case ast::MaterialKey::Emission: m.emission = vec3f(p.values); break;
        case ast::MaterialKey::Ambient: m.ambient = vec3f(p.values); break;
        case ast::MaterialKey::Diffuse: m.diffuse = vec3f(p.values); break;
        case ast::MaterialKey::Specular: m.specular = vec3f(p.values); break;
        case ast::MaterialKey::Shininess: m.shininess = float(p.values[0]); break;
        case ast::MaterialKey::Alpha: m.alpha = float(p.values[0]); break;
        }
    }
    define(s_.scene.materials, s_.materials, c.name, "material", std::move(m));
}

void Lowerer::lower(const ast::SetMaterial& c) {
    state_.material = lookup(s_.materials, c.name, "material");
}

void Lowerer::lower(const ast::DefTexture& c) {
    Texture t;
    t.name = c.name.text;
    t.file = c.file.text;
    std::vector<std::string> tried;
    t.path = s_.resolve(c.file.text, base_dir_, &tried);
    if (t.path.empty()) {
        std::string where;
        for (const auto& d : tried) where += (where.empty() ? "" : ", ") + d;
        error(c.file.offset(),
              "cannot find texture image '" + shown(c.file.text) + "' (looked for " + where + ")");
    }
    if (s_.options.images) {
        try {
            Image img = s_.options.images->read(t.path);
            t.width = img.width;
            t.height = img.height;
            t.components = img.components;
        } catch (const std::exception& e) {
            // The reader's message names the file again ("cannot read image
            // 'PATH': why"); keep only the why.
            std::string why = e.what();
            const std::string again = "cannot read image '" + t.path + "': ";
            if (why.compare(0, again.size(), again) == 0) why.erase(0, again.size());
            error(c.file.offset(), "cannot read texture image '" + c.file.text + "': " + why);
        }
    } else if (std::FILE* f = std::fopen(t.path.c_str(), "rb")) {
        std::fclose(f);
    } else {
        error(c.file.offset(), "cannot read texture image '" + c.file.text + "'");
    }
    bool seen[5] = {};
    static const char* words[] = {"minfilter", "magfilter", "wrap", "wraps", "wrapt"};
    for (const auto& p : c.props) {
        if (seen[int(p.key)])
            error(p.offset(), std::string("'") + words[int(p.key)] + "' given twice in texture '" +
                                  t.name + "'");
        seen[int(p.key)] = true;
        const Wrap w = p.value == "clamp" ? Wrap::Clamp : Wrap::Repeat;
        switch (p.key) {
        case ast::TextureKey::MinFilter:
            t.min_filter = p.value == "point"       ? MinFilter::Point
                           : p.value == "trilinear" ? MinFilter::Trilinear
                                                    : MinFilter::Bilinear;
            break;
        case ast::TextureKey::MagFilter:
            t.mag_filter = p.value == "point" ? MagFilter::Point : MagFilter::Bilinear;
            break;
        case ast::TextureKey::Wrap: t.wrap_s = t.wrap_t = w; break;
        case ast::TextureKey::WrapS: t.wrap_s = w; break;
        case ast::TextureKey::WrapT: t.wrap_t = w; break;
        }
    }
    define(s_.scene.textures, s_.textures, c.name, "texture", std::move(t));
}

void Lowerer::lower(const ast::SetTexture& c) {
    // `off` is an enumerated word, so case-insensitive like every keyword
    // (NPSGDL2.md §1): `settexture Off` turns texturing off.
    if (is_off(c.name.text))
        state_.texture = -1;
    else
        state_.texture = lookup(s_.textures, c.name, "texture");
}

void Lowerer::lower(const ast::DefTexEnv& c) {
    TexEnv e;
    e.name = c.name.text;
    e.mode = c.mode == "decal"   ? TexEnvMode::Decal
             : c.mode == "blend" ? TexEnvMode::Blend
                                 : TexEnvMode::Modulate;
    if (!c.color.empty()) {
        // The colour's numbers follow NAME, MODE and the word 'color'.
        check_range(c.color, c.offset(), 4, 0, 1, "texture environment colour components");
        e.color = {float(c.color[0]), float(c.color[1]), float(c.color[2]), float(c.color[3])};
    }
    define(s_.scene.texenvs, s_.texenvs, c.name, "texture environment", std::move(e));
}

void Lowerer::lower(const ast::SetTexEnv& c) {
    if (is_off(c.name.text))
        state_.texenv = -1;
    else
        state_.texenv = lookup(s_.texenvs, c.name, "texture environment");
}

TexGen lowered_texgen(const ast::TexGen& c) {
    TexGen g;
    switch (c.kind) {
    case ast::TexGenKind::Off: break;
    case ast::TexGenKind::SphereMap: g.mode = TexGenMode::SphereMap; break;
    case ast::TexGenKind::Linear:
    case ast::TexGenKind::Contour:
        g.mode = c.kind == ast::TexGenKind::Linear ? TexGenMode::Linear : TexGenMode::Contour;
        g.s_plane = {c.planes[0], c.planes[1], c.planes[2], c.planes[3]};
        g.t_plane = {c.planes[4], c.planes[5], c.planes[6], c.planes[7]};
        break;
    }
    return g;
}

void Lowerer::lower(const ast::TexGen& c) { state_.texgen = lowered_texgen(c); }

void Lowerer::lower(const ast::LoadUnit& c) {
    std::vector<std::string> tried;
    std::string path = s_.resolve(c.file.text, base_dir_, &tried);
    if (path.empty()) {
        std::string where;
        for (const auto& d : tried) where += (where.empty() ? "" : ", ") + d;
        error(c.file.offset(),
              "cannot find unit '" + shown(c.file.text) + "' (looked for " + where + ")");
    }
    s_.load_file(path, int(node_), stack_.current(), state_, &src_, c.file.offset());
}

void Lowerer::lower(const ast::Bounds& c) {
    const double lo[] = {c.x0, c.y0, c.z0}, hi[] = {c.x1, c.y1, c.z1};
    for (int a = 0; a < 3; ++a)
        if (lo[a] > hi[a]) {
            const std::string axis(1, "xyz"[a]);
            error(token_offset(c.offset(), 1 + a),  // at the minimum
                  "bounds: the " + axis + " minimum " + number_text(lo[a]) + " exceeds the " +
                      axis + " maximum " + number_text(hi[a]));
        }
    Box box;
    for (int i = 0; i < 8; ++i)
        box.extend(transform_point(
            stack_.current(), {i & 1 ? c.x1 : c.x0, i & 2 ? c.y1 : c.y0, i & 4 ? c.z1 : c.z0}));
    node().bounds = std::make_pair(box.min, box.max);
    bounds_at_ = c.offset();
}

void Lowerer::lower(const ast::Origin& c) {
    node().origin = transform_point(stack_.current(), {c.x, c.y, c.z});
}

void Lowerer::lower(const ast::BeginDecal& c) {
    if (in_decal_) error(c.offset(), "begindecal inside a decal: decals do not nest");
    in_decal_ = true;
    decal_at_ = c.offset();
    decal_set_ = ++s_.decal_sets;
    decal_layer_ = 0;
}

void Lowerer::lower(const ast::EndDecal& c) {
    if (!in_decal_) error(c.offset(), "enddecal without begindecal");
    if (decal_layer_ == 0)
        warning(c.offset(), "empty decal: no primitive between begindecal and enddecal");
    else if (decal_layer_ == 1)
        warning(c.offset(), "decal has a base but no primitive drawn over it");
    in_decal_ = false;
}

void Lowerer::finish() {
    if (in_decal_) error(decal_at_, "begindecal is never closed by enddecal");
    if (!pushes_.empty())
        warning(pushes_.back(),
                "file ends with " + std::to_string(pushes_.size()) +
                    " matrix level(s) still pushed; this pushmatrix is never popped");
    const Node& n = s_.scene.nodes[node_];
    if (n.bounds) {
        const auto& [lo, hi] = *n.bounds;
        const double tol = 1e-6 * std::max(1.0, (hi - lo).norm());
        std::vector<std::uint32_t> todo{node_};
        while (!todo.empty()) {
            const Node& m = s_.scene.nodes[todo.back()];
            todo.pop_back();
            for (const auto& p : m.positions) {
                Vec3d q = p.cast<double>();
                if ((q.array() < lo.array() - tol).any() || (q.array() > hi.array() + tol).any()) {
                    warning(bounds_at_, "geometry lies outside the declared bounds (a vertex at " +
                                            number_text(q.x()) + " " + number_text(q.y()) + " " +
                                            number_text(q.z()) + ")");
                    return;
                }
            }
            todo.insert(todo.end(), m.children.begin(), m.children.end());
        }
    }
}

}  // namespace gdl::detail

namespace gdl::detail {
// lower_lights.cpp defines lights and light models through the same path.
template void Lowerer::define(std::vector<Light>&, std::unordered_map<std::string, int>&,
                              const ast::Name&, const char*, Light);
template void Lowerer::define(std::vector<LightModel>&, std::unordered_map<std::string, int>&,
                              const ast::Name&, const char*, LightModel);
}  // namespace gdl::detail
