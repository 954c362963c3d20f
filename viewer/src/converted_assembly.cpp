#include "gdl/viewer/converted_assembly.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <cmath>

namespace gdl::viewer {
namespace {

// gdl2gltf writes each frame's rest matrix as floats (glTF's), in model
// units: a conversion of the same assembly agrees to far better than this.
bool same_placement(const osg::Matrixd& a, const osg::Matrixd& b) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const double tolerance = r == 3 ? 1e-3 * (1 + std::abs(b(r, c))) : 1e-4;
            if (std::abs(a(r, c) - b(r, c)) > tolerance) return false;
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
                            to_osg(local_transform(assembly_, rest, int(f)))))
            throw Error(path + ": node '" + frame.name +
                        "' is not where the assembly's rest posture puts its frame: the file is "
                        "not a conversion of " +
                        (assembly_.file.empty() ? std::string("this assembly") : assembly_.file) +
                        hint);
    }
}

void ConvertedAssembly::set_posture(const Posture& posture) {
    pose_frames(frames_, assembly_, posture);
}

}  // namespace gdl::viewer
