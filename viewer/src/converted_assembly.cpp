#include "gdl/viewer/converted_assembly.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <cmath>

namespace gdl::viewer {
namespace {

// gdl2gltf writes each frame's rest matrix as floats (glTF's), in model
// units: a conversion of the same assembly agrees to far better than this.
// `a` is the file's, its translation in numbers_per_unit per model unit.
bool same_placement(const osg::Matrixd& a, const osg::Matrixd& b, double numbers_per_unit) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const double got = r == 3 ? a(r, c) / numbers_per_unit : a(r, c);
            const double tolerance = r == 3 ? 1e-3 * (1 + std::abs(b(r, c))) : 1e-4;
            if (std::abs(got - b(r, c)) > tolerance) return false;
        }
    return true;
}

}  // namespace

ConvertedAssembly::ConvertedAssembly(Assembly assembly, const std::string& path)
    : assembly_(std::move(assembly)), model_(read_with_assimp(path)) {
    const std::string hint =
        " (convert the assembly with `gdl2gltf " +
        (assembly_.file.empty() ? std::string("ROBOT.assembly") : assembly_.file) +
        " -o ROBOT.glb`)";
    const Posture rest = rest_posture(assembly_);
    // The file's numbers per assembly unit, from the first frame placed away
    // from its parent: 1 for gdl2gltf's conversions (their frames keep the
    // assembly's numbers under a root node that makes them metres), 0.01 for
    // a glTF whose frames are metres of a centimetre assembly.
    for (std::size_t f = 0; f < assembly_.frames.size(); ++f) {
        const double along = local_transform(assembly_, rest, int(f)).topRightCorner<3, 1>().norm();
        auto it = model_.nodes.find(assembly_.frames[f].name);
        if (along < 1e-9 || it == model_.nodes.end()) continue;
        const double ratio = it->second->getMatrix().getTrans().length() / along;
        if (std::abs(ratio - 1) > 1e-6) numbers_per_unit_ = ratio;
        break;
    }
    frames_.resize(assembly_.frames.size());
    for (std::size_t f = 0; f < assembly_.frames.size(); ++f) {
        const AssemblyFrame& frame = assembly_.frames[f];
        auto it = model_.nodes.find(frame.name);
        if (it == model_.nodes.end())
            throw Error(path + ": no node named '" + frame.name + "' for the assembly's frame" +
                        hint);
        frames_[f] = it->second;
        if (frame.parent >= 0) {
            const osg::MatrixTransform* parent = frames_[std::size_t(frame.parent)].get();
            if (frames_[f]->getNumParents() != 1 || frames_[f]->getParent(0) != parent)
                throw Error(path + ": node '" + frame.name + "' does not hang under node '" +
                            assembly_.frames[std::size_t(frame.parent)].name +
                            "' as its frame does in the assembly" + hint);
        }
        if (!same_placement(frames_[f]->getMatrix(),
                            to_osg(local_transform(assembly_, rest, int(f))), numbers_per_unit_))
            throw Error(path + ": node '" + frame.name +
                        "' is not where the assembly's rest posture puts its frame: the file is "
                        "not a conversion of " +
                        (assembly_.file.empty() ? std::string("this assembly") : assembly_.file) +
                        hint);
    }
}

void ConvertedAssembly::set_posture(const Posture& posture) {
    pose_frames(frames_, assembly_, posture, numbers_per_unit_);
}

}  // namespace gdl::viewer
