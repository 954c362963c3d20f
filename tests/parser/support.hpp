// Shared helpers of the parser conformance tests (../shared/NPSGDL2.md).
// Inline cases load text through gdl::Session::load_text under the name
// "test.gdl", resolving relative names against the repository root (the
// tests' working directory).
#pragma once

#include <catch2/catch.hpp>

#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gdltest {

using Tri = std::array<std::uint32_t, 3>;

struct Loaded {
    std::unique_ptr<gdl::Session> session;
    std::uint32_t root = 0;

    const gdl::Scene& scene() const { return session->scene(); }
    const gdl::Node& node() const { return scene().nodes.at(root); }
    const gdl::Node& child(std::size_t i) const { return scene().nodes.at(node().children.at(i)); }
    const gdl::Primitive& prim(std::size_t i) const { return node().primitives.at(i); }
    const gdl::State& state_of(const gdl::Primitive& p) const { return scene().states.at(p.state); }
    const gdl::Material& material_of(const gdl::Primitive& p) const {
        return scene().materials.at(std::size_t(state_of(p).material));
    }
    std::vector<gdl::Diagnostic> warnings() const {
        std::vector<gdl::Diagnostic> out;
        for (const auto& d : session->diagnostics().all())
            if (d.severity == gdl::Severity::Warning) out.push_back(d);
        return out;
    }
};

inline Loaded load(std::string_view text, gdl::LoadOptions options = {},
                   const std::string& base_dir = ".") {
    Loaded l;
    l.session = std::make_unique<gdl::Session>(std::move(options));
    l.root = l.session->load_text(text, "test.gdl", base_dir);
    return l;
}

inline Loaded load_file(const std::string& path, gdl::LoadOptions options = {}) {
    Loaded l;
    l.session = std::make_unique<gdl::Session>(std::move(options));
    l.root = l.session->load(path);
    return l;
}

// The error that loading `text` must raise. Fails the test when there is none.
inline gdl::ParseError error_in(std::string_view text, gdl::LoadOptions options = {},
                                const std::string& base_dir = ".") {
    gdl::Session s(std::move(options));
    try {
        s.load_text(text, "test.gdl", base_dir);
    } catch (const gdl::ParseError& e) {
        return e;
    }
    FAIL("no ParseError for:\n" << text);
    throw std::logic_error("unreachable");
}

inline gdl::ParseError error_in_file(const std::string& path, gdl::LoadOptions options = {}) {
    gdl::Session s(std::move(options));
    try {
        s.load(path);
    } catch (const gdl::ParseError& e) {
        return e;
    }
    FAIL("no ParseError for " << path);
    throw std::logic_error("unreachable");
}

// The triangles of a primitive as triples of node vertex indices, in the
// winding they are drawn with (strips: odd triangles swapped, as GL does).
inline std::vector<Tri> triangles(const gdl::Node& n, const gdl::Primitive& p) {
    std::vector<Tri> out;
    gdl::for_each_triangle_index(n, p, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        out.push_back({a, b, c});
    });
    return out;
}

inline Eigen::Vector3d pos(const gdl::Node& n, std::uint32_t i) {
    return n.positions.at(i).cast<double>();
}

// Twice the signed area vector of a triangle (its unnormalized normal).
inline Eigen::Vector3d area_vector(const gdl::Node& n, const Tri& t) {
    return (pos(n, t[1]) - pos(n, t[0])).cross(pos(n, t[2]) - pos(n, t[0]));
}

// Maps every triangle's vertices back to the index of the source vertex with
// the same position in `source` (a primitive's vertices as written, all
// distinct), so tests can speak of "vertex 3" however the lowering stores it.
inline std::vector<Tri> source_triangles(const gdl::Node& n, const gdl::Primitive& p,
                                         const std::vector<Eigen::Vector3d>& source) {
    std::vector<Tri> out;
    for (const Tri& t : triangles(n, p)) {
        Tri s{};
        for (int k = 0; k < 3; ++k) {
            std::uint32_t found = 0xffffffffu;
            for (std::uint32_t i = 0; i < source.size(); ++i)
                if ((source[i] - pos(n, t[std::size_t(k)])).norm() < 1e-6) found = i;
            REQUIRE(found != 0xffffffffu);
            s[std::size_t(k)] = found;
        }
        out.push_back(s);
    }
    return out;
}

// The same triangle regardless of which vertex is written first.
inline Tri rotate_min_first(Tri t) {
    while (!(t[0] <= t[1] && t[0] <= t[2])) t = {t[1], t[2], t[0]};
    return t;
}

using gdl::test::first_line;
using gdl::test::read_file;

}  // namespace gdltest

// Component-wise approximate comparison with the failing component shown.
#define CHECK_VEC3(v, X, Y, Z)                                            \
    do {                                                                  \
        const Eigen::Vector3d check_vec3_v = (v).template cast<double>(); \
        CHECK(check_vec3_v.x() == Approx(X).margin(1e-5));                \
        CHECK(check_vec3_v.y() == Approx(Y).margin(1e-5));                \
        CHECK(check_vec3_v.z() == Approx(Z).margin(1e-5));                \
    } while (0)

// An error at an exact line and column whose message contains `text`.
#define CHECK_ERROR_AT(err, LINE, COL, text)                              \
    do {                                                                  \
        const gdl::ParseError& check_err = (err);                         \
        INFO(check_err.what());                                           \
        CHECK(check_err.line() == (LINE));                                \
        CHECK(check_err.column() == (COL));                               \
        CHECK_THAT(check_err.message(), Catch::Matchers::Contains(text)); \
    } while (0)
