// Writes text fast: numbers through std::to_chars into a 1 MiB buffer, one
// row of vertices computed at a time, so a 2-million-triangle terrain takes
// seconds and its memory stays small whatever its size.
#include "terrain_writer.hpp"

#include "gdl/exit_code.hpp"
#include "gdl/output_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace gdl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A buffer over a gdl::OutputFile: the file appears at its path on commit()
// only, whole.
class TextFile {
public:
    explicit TextFile(const std::string& path) : file_(out_.add(path)) { buf_.resize(1 << 20); }
    void put(const char* s) {
        while (*s) put_char(*s++);
    }
    void put_char(char c) {
        if (n_ == buf_.size()) flush();
        buf_[n_++] = c;
    }
    void put(double v, int decimals) {
        if (buf_.size() - n_ < 64) flush();
        if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.00"
        auto r = std::to_chars(buf_.data() + n_, buf_.data() + buf_.size(), v,
                               std::chars_format::fixed, decimals);
        n_ = std::size_t(r.ptr - buf_.data());
    }
    void put(std::uint64_t v) {
        if (buf_.size() - n_ < 32) flush();
        auto r = std::to_chars(buf_.data() + n_, buf_.data() + buf_.size(), v);
        n_ = std::size_t(r.ptr - buf_.data());
    }
    std::uint64_t commit() {
        flush();
        out_.commit();
        return bytes_;
    }

private:
    void flush() {
        file_.write(buf_.data(), n_);
        bytes_ += n_;
        n_ = 0;
    }
    OutputSet out_;
    OutputFile& file_;
    std::vector<char> buf_;
    std::size_t n_ = 0;
    std::uint64_t bytes_ = 0;
};

// A sum of plane waves scaled into [0, amplitude]: smooth hills at several
// wavelengths, the same for any grid resolution.
class Heightfield {
public:
    explicit Heightfield(const TerrainSettings& s) : size_(s.size), amplitude_(s.amplitude) {
        std::mt19937 rng(s.seed);
        std::uniform_real_distribution<double> u(0, 1);
        const double freq[kWaves] = {1.3, 2.1, 3.7, 5.9, 9.4, 15.1};
        for (int k = 0; k < kWaves; ++k) {
            double th = 2 * kPi * u(rng);
            waves_[k] = {2 * kPi * freq[k] * std::cos(th) / size_,
                         2 * kPi * freq[k] * std::sin(th) / size_, 2 * kPi * u(rng), 1.0 / (1 + k)};
            weight_ += waves_[k].a;
        }
    }
    // Height and its gradient at (x, z).
    void sample(double x, double z, double& h, double& dx, double& dz) const {
        double s = 0;
        dx = dz = 0;
        for (const Wave& w : waves_) {
            double ph = w.kx * x + w.kz * z + w.phase;
            s += w.a * std::sin(ph);
            double c = w.a * std::cos(ph);
            dx += c * w.kx;
            dz += c * w.kz;
        }
        double scale = 0.5 * amplitude_ / weight_;
        h = amplitude_ * 0.5 + scale * s;
        dx *= scale;
        dz *= scale;
    }

private:
    static constexpr int kWaves = 6;
    struct Wave {
        double kx, kz, phase, a;
    };
    std::array<Wave, kWaves> waves_{};
    double size_, amplitude_, weight_ = 0;
};

struct Vertex {
    double p[3], n[3];
};

void row(const Heightfield& hf, const TerrainSettings& s, std::uint32_t j,
         std::vector<Vertex>& out) {
    out.resize(s.cells + 1);
    double d = s.size / s.cells, z = -s.size / 2 + j * d;
    for (std::uint32_t i = 0; i <= s.cells; ++i) {
        double x = -s.size / 2 + i * d, h, gx, gz;
        hf.sample(x, z, h, gx, gz);
        double len = std::sqrt(gx * gx + 1 + gz * gz);
        out[i] = {{x, h, z}, {-gx / len, 1 / len, -gz / len}};
    }
}

// A cell's face normal: the Newell normal of its four corners (the average
// of its two triangles' when they are not in one plane), unit length.
std::array<double, 3> cell_normal(const Vertex* const (&q)[4]) {
    std::array<double, 3> n{};
    for (int i = 0; i < 4; ++i) {
        const double* a = q[i]->p;
        const double* b = q[(i + 1) % 4]->p;
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c /= len;
    return n;
}

// Cell i between rows a and b, counter-clockwise seen from above: its strip
// 0 1 3 2 gives the polygons' two triangles, with the same diagonal.
void cell(const std::vector<Vertex>& a, const std::vector<Vertex>& b, std::uint32_t i,
          const Vertex* (&q)[4]) {
    q[0] = &a[i], q[1] = &b[i], q[2] = &b[i + 1], q[3] = &a[i + 1];
}

void gdl_vertex(TextFile& f, const Vertex& v, bool normals) {
    f.put("  ");
    for (int k = 0; k < 3; ++k) {
        if (k) f.put_char(' ');
        f.put(v.p[k], 2);
    }
    if (normals)
        for (int k = 0; k < 3; ++k) {
            f.put_char(' ');
            f.put(v.n[k], 4);
        }
    f.put_char('\n');
}

std::uint64_t write_gdl(const TerrainSettings& s, const Heightfield& hf) {
    TextFile f(s.gdl_path);
    f.put("/* Synthetic terrain for the benchmarks, written by gdl_terrain_gen: ");
    f.put(std::uint64_t(2) * s.cells * s.cells);
    f.put(s.mesh == TerrainMesh::TMesh   ? " triangles as tmesh strips */\n"
          : s.mesh == TerrainMesh::Quads ? " triangles as quads with face normals */\n"
                                         : " triangles as polygons */\n");
    if (!s.material.empty()) f.put(("setmaterial " + s.material + "\n").c_str());
    if (!s.texture.empty()) {
        f.put(("settexture " + s.texture + "\nsettexenv " + s.texenv + "\n").c_str());
        f.put("texgen linear 0.01 0 0 0   0 0 0.01 0   // 1 m tiles\n");
    }
    const char* layout = s.vertex_normals ? " vertexnormals\n" : "\n";
    std::vector<Vertex> a, b;
    row(hf, s, 0, a);
    for (std::uint32_t j = 0; j < s.cells; ++j) {
        row(hf, s, j + 1, b);
        if (s.mesh == TerrainMesh::TMesh) {
            // Row j then row j+1 at each x: the first triangle faces up, and
            // IRIS GL keeps that winding along the strip.
            f.put("tmesh ");
            f.put(std::uint64_t(2) * (s.cells + 1));
            f.put(layout);
            for (std::uint32_t i = 0; i <= s.cells; ++i) {
                gdl_vertex(f, a[i], s.vertex_normals);
                gdl_vertex(f, b[i], s.vertex_normals);
            }
        } else if (s.mesh == TerrainMesh::Quads) {
            for (std::uint32_t i = 0; i < s.cells; ++i) {
                const Vertex* q[4];
                cell(a, b, i, q);
                f.put("polygon 4 normal");
                for (double c : cell_normal(q)) f.put_char(' '), f.put(c, 4);
                f.put_char('\n');
                for (const Vertex* v : q) gdl_vertex(f, *v, false);
            }
        } else {
            for (std::uint32_t i = 0; i < s.cells; ++i) {
                const Vertex* tri[2][3] = {{&a[i], &b[i], &a[i + 1]},
                                           {&a[i + 1], &b[i], &b[i + 1]}};
                for (auto& t : tri) {
                    f.put("polygon 3");
                    f.put(layout);
                    for (const Vertex* v : t) gdl_vertex(f, *v, s.vertex_normals);
                }
            }
        }
        std::swap(a, b);
    }
    return f.commit();
}

std::uint64_t write_obj(const TerrainSettings& s, const Heightfield& hf) {
    TextFile f(s.obj_path);
    const bool textured = !s.texture.empty();
    f.put(
        "# Synthetic terrain for the benchmarks, written by gdl_terrain_gen (same geometry as its "
        "GDL)\n");
    std::vector<Vertex> r;
    for (std::uint32_t j = 0; j <= s.cells; ++j) {
        row(hf, s, j, r);
        for (const Vertex& v : r) {
            f.put("v ");
            f.put(v.p[0], 2), f.put_char(' '), f.put(v.p[1], 2), f.put_char(' '), f.put(v.p[2], 2);
            f.put_char('\n');
            if (textured) {
                // The GDL's texgen, s = x / 100 and t = z / 100, as written:
                // from the position's two decimals, exactly.
                f.put("vt ");
                f.put(std::round(v.p[0] * 100) / 10000, 4), f.put_char(' ');
                f.put(std::round(v.p[2] * 100) / 10000, 4);
                f.put_char('\n');
            }
            if (s.vertex_normals) {
                f.put("vn ");
                f.put(v.n[0], 4), f.put_char(' '), f.put(v.n[1], 4), f.put_char(' '),
                    f.put(v.n[2], 4);
                f.put_char('\n');
            }
        }
    }
    const std::uint64_t w = s.cells + 1;
    if (s.mesh == TerrainMesh::Quads) {
        // Each face's normal just before it; face k uses normal k.
        std::vector<Vertex> a, b;
        row(hf, s, 0, a);
        std::uint64_t k = 0;
        for (std::uint32_t j = 0; j < s.cells; ++j) {
            row(hf, s, j + 1, b);
            for (std::uint32_t i = 0; i < s.cells; ++i) {
                const Vertex* q[4];
                cell(a, b, i, q);
                const std::array<double, 3> n = cell_normal(q);
                f.put("vn ");
                f.put(n[0], 4), f.put_char(' '), f.put(n[1], 4), f.put_char(' '), f.put(n[2], 4);
                f.put("\nf");
                ++k;
                const std::uint64_t a0 = j * w + i + 1, b0 = a0 + w;  // 1-based, as cell()
                for (std::uint64_t v : {a0, b0, b0 + 1, a0 + 1}) {
                    f.put_char(' '), f.put(v), f.put_char('/');
                    if (textured) f.put(v);
                    f.put_char('/'), f.put(k);
                }
                f.put_char('\n');
            }
            std::swap(a, b);
        }
        return f.commit();
    }
    auto index = [&](std::uint64_t i) {
        f.put(i);
        if (textured) f.put_char('/'), f.put(i);
        if (s.vertex_normals) f.put(textured ? "/" : "//"), f.put(i);
    };
    for (std::uint64_t j = 0; j < s.cells; ++j)
        for (std::uint64_t i = 0; i < s.cells; ++i) {
            std::uint64_t a0 = j * w + i + 1, a1 = a0 + 1, b0 = a0 + w, b1 = b0 + 1;  // 1-based
            const std::uint64_t tri[2][3] = {{a0, b0, a1}, {a1, b0, b1}};  // the GDL's diagonals
            for (auto& t : tri) {
                f.put("f ");
                index(t[0]), f.put_char(' '), index(t[1]), f.put_char(' '), index(t[2]);
                f.put_char('\n');
            }
        }
    return f.commit();
}

}  // namespace

TerrainReport write_terrain(const TerrainSettings& s) {
    if (s.cells == 0 || s.size <= 0) throw UsageError("cells and size must be positive");
    Heightfield hf(s);
    TerrainReport r;
    r.triangles = std::uint64_t(2) * s.cells * s.cells;
    r.vertices = std::uint64_t(s.cells + 1) * (s.cells + 1);
    if (!s.gdl_path.empty()) r.gdl_bytes = write_gdl(s, hf);
    if (!s.obj_path.empty()) r.obj_bytes = write_obj(s, hf);
    return r;
}

}  // namespace gdl
