// Frames, postures and forward kinematics of an Assembly.
#include "gdl/assembly.hpp"

namespace gdl {

const char* to_string(FrameKind k) {
    switch (k) {
    case FrameKind::Root: return "root";
    case FrameKind::Static: return "scs";
    case FrameKind::Joint: return "joint";
    case FrameKind::Free: return "free";
    }
    return "?";
}

namespace {
template <class T>
int find_named(const std::vector<T>& v, std::string_view name) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i].name == name) return int(i);
    return -1;
}
}  // namespace

int Assembly::find_frame(std::string_view n) const { return find_named(frames, n); }
int Assembly::find_part(std::string_view n) const { return find_named(parts, n); }
int Assembly::find_lod(std::string_view n) const { return find_named(lods, n); }

int Assembly::frame(std::string_view n) const {
    int f = find_frame(n);
    if (f < 0) throw Error("assembly '" + name + "' has no frame '" + std::string(n) + "'");
    return f;
}

Mat4d translation(const Vec3d& t) {
    Mat4d m = Mat4d::Identity();
    m.block<3, 1>(0, 3) = t;
    return m;
}

void Posture::set_angle(const Assembly& a, std::string_view joint, double degrees) {
    int f = a.frame(joint);
    if (a.frames[f].kind != FrameKind::Joint)
        throw Error("frame '" + std::string(joint) + "' is not a joint");
    angles.at(f) = degrees;
}

double Posture::angle(const Assembly& a, std::string_view joint) const {
    return angles.at(a.frame(joint));
}

Posture rest_posture(const Assembly& a) {
    Posture p;
    p.angles.assign(a.frames.size(), 0.0);
    p.placements.assign(a.frames.size(), Mat4d::Identity());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        const AssemblyFrame& f = a.frames[i];
        if (f.kind == FrameKind::Joint) p.angles[i] = f.rest;
        if (f.kind == FrameKind::Free) p.placements[i] = f.offset;
    }
    return p;
}

Mat4d local_transform(const Assembly& a, const Posture& p, int frame) {
    const AssemblyFrame& f = a.frames.at(std::size_t(frame));
    switch (f.kind) {
    case FrameKind::Root: return Mat4d::Identity();
    case FrameKind::Static: return f.offset;
    case FrameKind::Joint: return rotation(2, f.angle_offset + p.angles.at(std::size_t(frame)));
    case FrameKind::Free: return p.placements.at(std::size_t(frame));
    }
    return Mat4d::Identity();
}

std::vector<Mat4d> world_transforms(const Assembly& a, const Posture& p) {
    std::vector<Mat4d> w(a.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        Mat4d l = local_transform(a, p, int(i));
        int parent = a.frames[i].parent;
        w[i] = parent < 0 ? l : Mat4d(w[std::size_t(parent)] * l);  // parents precede children
    }
    return w;
}

}  // namespace gdl
