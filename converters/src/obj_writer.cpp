// Wavefront OBJ + MTL writer. OBJ has no node hierarchy, so node transforms
// are baked; its texture coordinates are bottom-up like IRIS GL's, so (s, t)
// are written as they are.
#include "gdl/output_file.hpp"
#include "writers.hpp"

#include <Eigen/Geometry>

#include <charconv>
#include <map>

namespace gdl {
namespace {

// Text through a 1 MiB buffer with std::to_chars: OBJ for a 2-million-
// triangle terrain is ~150 MB, and iostreams would dominate the run time.
class TextSink {
public:
    explicit TextSink(OutputFile& out) : out_(out) { buf_.reserve(kSize + 256); }
    ~TextSink() = default;
    void flush() {
        out_.write(buf_.data(), buf_.size());
        buf_.clear();
    }
    TextSink& operator<<(const std::string& s) {
        buf_ += s;
        maybe_flush();
        return *this;
    }
    TextSink& operator<<(const char* s) { return *this << std::string(s); }
    void number(float f) {
        char tmp[32];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, f);
        buf_.append(tmp, r.ptr);
    }
    void number(std::size_t n) {
        char tmp[24];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, n);
        buf_.append(tmp, r.ptr);
    }
    void line(const char* tag, const float* v, int n) {
        buf_ += tag;
        for (int i = 0; i < n; ++i) {
            buf_ += ' ';
            number(v[i]);
        }
        buf_ += '\n';
        maybe_flush();
    }
    void put(char c) { buf_ += c; }
    void maybe_flush() {
        if (buf_.size() >= kSize) flush();
    }

private:
    static constexpr std::size_t kSize = std::size_t(1) << 20;
    OutputFile& out_;
    std::string buf_;
};

// OBJ and MTL names end at whitespace.
std::string obj_name(const std::string& s) {
    std::string out;
    for (char c : s) out += (c == ' ' || c == '\t' || c == '\n' || c == '\r') ? '_' : c;
    return out.empty() ? "unnamed" : out;
}

void write_mtl(TextSink& mtl, const ExportModel& model, const ExportMaterial& m,
               const std::string& name, const std::string& map) {
    mtl << "newmtl " << name << "\n";
    // IRIS GL's lmcolor gives vertex colours the diffuse role; OBJ readers
    // that know vertex colours use them instead of Kd.
    const Vec3f kd = m.vertex_colors ? Vec3f(1, 1, 1) : Vec3f(m.base_color.head<3>());
    mtl.line("Ka", m.ambient.data(), 3);
    mtl.line("Kd", kd.data(), 3);
    mtl.line("Ks", m.specular.data(), 3);
    if (!m.emissive.isZero()) mtl.line("Ke", m.emissive.data(), 3);
    mtl.line("Ns", &m.shininess, 1);  // both are Phong exponents
    const float d = m.base_color.w();
    mtl.line("d", &d, 1);
    mtl << (m.shading == ShadingModel::Unlit ? "illum 0\n" : "illum 2\n");
    if (!map.empty()) mtl << "map_Kd " << map << "\n";
    mtl << "\n";
    (void)model;
}

}  // namespace

void write_obj(const ExportModel& model, const std::string& path) {
    OutputSet outputs;
    std::string mtl_path = path;
    const auto dot = mtl_path.find_last_of('.');
    if (dot != std::string::npos && mtl_path.find('/', dot) == std::string::npos)
        mtl_path.resize(dot);
    mtl_path += ".mtl";

    // Images first (beside the OBJ), then the MTL, then the OBJ naming it.
    std::map<int, std::string> image_file = add_images_beside(outputs, model, path);
    OutputFile& mtl_file = outputs.add(mtl_path);
    OutputFile& obj_file = outputs.add(path);
    TextSink mtl(mtl_file), obj(obj_file);
    mtl << "# written by gdl2gltf from NPSGDL2\n\n";
    obj << "# written by gdl2gltf from NPSGDL2\n";
    obj << "mtllib " << base_name(mtl_path) << "\n";

    std::map<std::uint32_t, std::string> material_name;
    std::size_t base_v = 1, base_vt = 1, base_vn = 1;  // OBJ indices are 1-based and global
    for (const ExportNode& n : model.nodes) {
        if (n.primitives.empty()) continue;
        const Mat4d world = model.world_transform(n);
        const bool moved = !world.isIdentity(1e-12);
        const Eigen::Matrix3f normal_matrix =
            world.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
        obj << "o " << obj_name(n.name) << "\n";
        for (const ExportPrimitive& p : n.primitives) {
            auto named = material_name.find(p.material);
            if (named == material_name.end()) {
                const ExportMaterial& m = model.materials[p.material];
                const std::string name =
                    "m" + std::to_string(material_name.size()) + "_" + obj_name(m.name);
                write_mtl(mtl, model, m, name, m.image >= 0 ? image_file[m.image] : "");
                named = material_name.emplace(p.material, name).first;
            }
            const std::size_t count = p.vertices.size();
            for (std::size_t i = 0; i < count; ++i) {
                Vec3f v = model.position(n, p, i);
                if (moved) v = (world * v.cast<double>().homogeneous()).head<3>().cast<float>();
                if (p.colors) {
                    const Vec4f c = model.color(n, p, i);
                    const float vc[6] = {v.x(), v.y(), v.z(), c.x(), c.y(), c.z()};
                    obj.line("v", vc, 6);  // the common "v x y z r g b" extension
                } else {
                    obj.line("v", v.data(), 3);
                }
            }
            if (p.normals)
                for (std::size_t i = 0; i < count; ++i) {
                    Vec3f nv = model.normal(n, p, i);
                    if (moved) nv = (normal_matrix * nv).normalized();
                    obj.line("vn", nv.data(), 3);
                }
            if (p.texcoords)
                for (std::size_t i = 0; i < count; ++i) obj.line("vt", model.st(n, p, i).data(), 2);
            obj << "usemtl " << named->second << "\n";
            const std::size_t per = p.lines ? 2 : 3;
            for (std::size_t k = 0; k + per <= p.indices.size(); k += per) {
                obj.put(p.lines ? 'l' : 'f');
                for (std::size_t j = 0; j < per; ++j) {
                    const std::size_t ix = p.indices[k + j];
                    obj.put(' ');
                    obj.number(base_v + ix);
                    if (!p.lines && (p.texcoords || p.normals)) {
                        obj.put('/');
                        if (p.texcoords) obj.number(base_vt + ix);
                        if (p.normals) {
                            obj.put('/');
                            obj.number(base_vn + ix);
                        }
                    }
                }
                obj.put('\n');
                obj.maybe_flush();
            }
            base_v += count;
            if (p.texcoords) base_vt += count;
            if (p.normals) base_vn += count;
        }
    }
    mtl.flush();
    obj.flush();
    outputs.commit();
}

}  // namespace gdl
