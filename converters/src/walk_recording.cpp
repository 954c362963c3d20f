// A recorded walk as an animated glTF: the assembly's scene as gdl2gltf
// exports it, the world beside it, and one LINEAR channel per joint rotation
// and free-frame translation and rotation.
#include "gdl/walk_recording.hpp"

#include "gdl/convert.hpp"
#include "gdl/imageio.hpp"
#include "gdl/length_unit.hpp"
#include "gdl/scene_geometry.hpp"
#include "gltf_animation.hpp"
#include "key_reduction.hpp"
#include "world_scene.hpp"
#include "writers.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

namespace gdl {
namespace {

bool binary_output(const std::string& path) {
    std::string ext = base_name(path);
    const auto dot = ext.find_last_of('.');
    ext = dot == std::string::npos ? "" : ext.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == "glb") return true;
    if (ext == "gltf") return false;
    throw Error("cannot record to '" + path + "': a recording is a .glb or .gltf file");
}

void check_samples(const Assembly& a, const std::vector<PostureSample>& samples) {
    if (samples.empty()) throw Error("a recording needs at least one posture sample");
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const PostureSample& s = samples[i];
        const std::string which = "posture sample " + std::to_string(i);
        if (!std::isfinite(s.time)) throw Error(which + ": the time is not a finite number");
        // glTF stores key times as floats: they must still increase as floats.
        if (i > 0 &&
            !(float(s.time - samples[0].time) > float(samples[i - 1].time - samples[0].time)))
            throw Error(which + ": time " + std::to_string(s.time) +
                        " s does not come after the previous sample's " +
                        std::to_string(samples[i - 1].time) + " s");
        if (s.posture.angles.size() != a.frames.size() ||
            s.posture.placements.size() != a.frames.size())
            throw Error(which + ": the posture has " + std::to_string(s.posture.angles.size()) +
                        " angles and " + std::to_string(s.posture.placements.size()) +
                        " placements; the assembly '" + a.name + "' has " +
                        std::to_string(a.frames.size()) + " frames");
    }
}

// One animated frame's samples, split into glTF's translation and rotation.
struct FrameTrack {
    std::uint32_t node = 0;   // ExportModel node
    bool translates = false;  // free frames; a joint only turns
    std::vector<Vec3d> translation;
    std::vector<Eigen::Quaterniond> rotation;
};

FrameTrack sample_frame(const Assembly& a, int frame, const std::vector<PostureSample>& samples) {
    FrameTrack t;
    t.translates = a.frames[std::size_t(frame)].kind == FrameKind::Free;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Mat4d m = local_transform(a, samples[i].posture, frame);
        const Eigen::Matrix3d r = m.block<3, 3>(0, 0);
        const bool rigid =
            (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
            r.determinant() > 0 && m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
        if (!rigid)
            throw Error("posture sample " + std::to_string(i) + ": the placement of '" +
                        a.frames[std::size_t(frame)].name +
                        "' is not a rotation and a translation (glTF animates no shear or scale)");
        Eigen::Quaterniond q(r);
        q.normalize();
        // Neighbouring keys in one hemisphere: readers that interpolate
        // quaternions component-wise (Blender) then turn the short way.
        if (!t.rotation.empty() && q.dot(t.rotation.back()) < 0) q.coeffs() = -q.coeffs();
        t.rotation.push_back(q);
        t.translation.push_back(m.block<3, 1>(0, 3));
    }
    return t;
}

// The export model's node of each frame, by the scene node build_scene made
// for it (named like the frame, from the assembly file).
std::map<int, std::uint32_t> frame_nodes(const Assembly& a, const Scene& scene,
                                         std::uint32_t assembly_file, const ExportModel& model) {
    std::map<std::uint32_t, std::uint32_t> export_of_scene;
    for (std::uint32_t e = 0; e < model.nodes.size(); ++e) export_of_scene[model.nodes[e].node] = e;
    std::map<std::string, std::uint32_t> scene_of_name;
    for (std::uint32_t n = 0; n < scene.nodes.size(); ++n)
        if (scene.nodes[n].file == assembly_file) scene_of_name.emplace(scene.nodes[n].name, n);
    std::map<int, std::uint32_t> out;
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
        const auto s = scene_of_name.find(a.frames[f].name);
        if (s == scene_of_name.end()) continue;
        const auto e = export_of_scene.find(s->second);
        // A frame with nothing below it and at the identity is not exported.
        if (e != export_of_scene.end()) out[int(f)] = e->second;
    }
    return out;
}

}  // namespace

RecordingReport write_walk_recording(const Assembly& a, const std::vector<PostureSample>& samples,
                                     const std::string& path, const RecordingOptions& options,
                                     Diagnostics* diagnostics) {
    const bool binary = binary_output(path);
    check_samples(a, samples);
    Diagnostics local;
    Diagnostics& diag = diagnostics ? *diagnostics : local;

    AssemblySceneOptions scene_options;
    scene_options.lod_level = 0;  // as gdl2gltf: the most detailed level
    scene_options.load = options.load;
    if (!scene_options.load.images) scene_options.load.images = &osg_image_reader();
    // The rest posture, as gdl2gltf builds it: the frames that move get their
    // sampled transforms from the animation and its first sample.
    Scene scene = build_scene(a, rest_posture(a), scene_options, &diag);
    const auto assembly_file = std::uint32_t(scene.files.size() - 1);
    ExportOptions export_options;
    export_options.scale = options.scale;
    export_options.images = scene_options.load.images;
    export_options.decal_extent = scene.bounding_box();
    // In metres, as gdl2gltf's conversion of the assembly (a world beside it
    // is taken to share its unit), unless the caller scales the numbers
    // itself: then they are its, of unknown unit.
    if (options.scale == 1 && metres_per_unit(a.units)) export_options.source_unit = a.units;
    if (options.world) {
        for (const Scene* w : options.world->scenes) append_scene(scene, *w);
        for (const TriangleSurface& s : options.world->surfaces)
            append_scene(scene, surface_scene(s));
    }
    ExportModel model = build_export_model(scene, export_options, diag);
    // A frame that walks kilometres out (terrain in UTM coordinates) is
    // keyed from its 100 m grid point, held by a node put above it: glTF
    // keys are floats, exact there only to tens of centimetres, a node's
    // translation is JSON's double.
    const double grid = kLocalGridCm * 0.01 / metres_per_unit(a.units).value_or(0.01);
    auto key_origin = [&](std::uint32_t node, const Vec3d& first) {
        const Vec3d c = grid_point(first, grid);
        if (c.isZero(0)) return c;
        Node held;
        held.name = model.nodes[node].name + ":origin";
        held.file = scene.nodes[model.nodes[node].node].file;
        scene.nodes.push_back(std::move(held));
        ExportNode origin;
        origin.node = std::uint32_t(scene.nodes.size() - 1);
        origin.name = scene.nodes.back().name;
        origin.transform.topRightCorner<3, 1>() = c * options.scale;
        origin.parent = model.nodes[node].parent;
        origin.children = {node};
        const auto at = std::uint32_t(model.nodes.size());
        std::vector<std::uint32_t>& siblings =
            origin.parent >= 0 ? model.nodes[std::size_t(origin.parent)].children : model.roots;
        std::replace(siblings.begin(), siblings.end(), node, at);
        model.nodes[node].parent = int(at);
        model.nodes.push_back(std::move(origin));
        return c;
    };

    std::vector<double> times;
    for (const PostureSample& s : samples) times.push_back(s.time - samples.front().time);
    GltfAnimation anim;
    anim.name = options.animation_name;
    std::map<std::vector<std::size_t>, std::size_t> times_of_keys;
    RecordingReport report;
    report.samples = samples.size();
    report.duration = times.back();
    report.triangles = model.triangle_count();
    auto add_track = [&](std::uint32_t node, AnimatedPath path_kind, const ReducedKeys& keys,
                         const auto& value_of) {
        auto [it, fresh] = times_of_keys.emplace(keys.keys, anim.times.size());
        if (fresh) {
            std::vector<float> t;
            for (std::size_t k : keys.keys) t.push_back(float(times[k]));
            anim.times.push_back(std::move(t));
        }
        GltfTrack track;
        track.node = node;
        track.path = path_kind;
        track.times = it->second;
        for (std::size_t k : keys.keys) value_of(k, track.values);
        anim.tracks.push_back(std::move(track));
        ++report.channels;
        report.keys += keys.keys.size();
    };
    for (const auto& [frame, node] : frame_nodes(a, scene, assembly_file, model)) {
        const FrameKind kind = a.frames[std::size_t(frame)].kind;
        if (kind != FrameKind::Joint && kind != FrameKind::Free) continue;
        FrameTrack t = sample_frame(a, frame, samples);
        const double scale = options.scale;
        GltfPose pose;
        const Eigen::Quaterniond& q0 = t.rotation.front();
        pose.rotation = {q0.x(), q0.y(), q0.z(), q0.w()};
        if (t.translates) {
            const Vec3d held = key_origin(node, t.translation.front());
            for (Vec3d& p : t.translation) p -= held;
            pose.translation = t.translation.front() * scale;
            const ReducedKeys keys =
                reduce_translation_keys(times, t.translation, options.reduction.position_tolerance);
            report.max_position_error = std::max(report.max_position_error, keys.max_error);
            add_track(node, AnimatedPath::Translation, keys,
                      [&](std::size_t k, std::vector<float>& v) {
                          for (int c = 0; c < 3; ++c)
                              v.push_back(float(t.translation[k][c] * scale));
                      });
        }
        const ReducedKeys keys = reduce_rotation_keys(
            times, t.rotation, options.reduction.angle_tolerance_deg, kMaxKeyGapDegrees);
        report.max_angle_error_deg = std::max(report.max_angle_error_deg, keys.max_error);
        add_track(node, AnimatedPath::Rotation, keys, [&](std::size_t k, std::vector<float>& v) {
            const Eigen::Quaterniond& q = t.rotation[k];
            for (double c : {q.x(), q.y(), q.z(), q.w()}) v.push_back(float(c));
        });
        anim.poses[node] = pose;
    }
    // As gdl2gltf: a missing output directory is made.
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec) &&
        !std::filesystem::create_directories(parent, ec) && ec)
        throw OutputError("cannot write '" + path + "': cannot create directory '" +
                          parent.string() + "': " + ec.message());
    write_gltf(model, path, binary, &anim);
    return report;
}

}  // namespace gdl
