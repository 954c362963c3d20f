// An assembly (docs/assembly.md) as a live OSG graph: built once, then posed
// any number of times. A posture change only sets the frames' matrices; no
// part is reloaded or rebuilt, so the walking robot can be posed every frame.
// Each `lod` becomes an osg::LOD with the file's ranges.
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <osg/LOD>
#include <osg/MatrixTransform>

#include <memory>
#include <vector>

namespace gdl::viewer {

// Sets frames[f]'s matrix to Assembly::frames[f]'s relative to its parent
// in `posture`: how AssemblyGraph and ConvertedAssembly pose their graphs.
// `numbers_per_unit` scales the translations: the graph's numbers per
// assembly unit (a conversion in metres of a centimetre assembly: 0.01).
void pose_frames(const std::vector<osg::ref_ptr<osg::MatrixTransform>>& frames,
                 const Assembly& assembly, const Posture& posture, double numbers_per_unit = 1);

class AssemblyGraph {
public:
    // Loads the assembly's libraries and parts (through build_scene, every
    // level of detail) and builds the graph in `posture`. Throws ParseError
    // from the part models, gdl::Error when a file cannot be read.
    AssemblyGraph(Assembly assembly, const Posture& posture, const AssemblySceneOptions& load = {},
                  BuildOptions build = {}, Diagnostics* diagnostics = nullptr);

    osg::Group* root() const { return graph_.root.get(); }
    const SceneGraph& graph() const { return graph_; }
    const Assembly& assembly() const { return assembly_; }
    const Scene& scene() const { return *scene_; }

    // Sets every frame's matrix relative to its parent; nothing else changes.
    void set_posture(const Posture&);
    // The MatrixTransform of Assembly::frames[index].
    osg::MatrixTransform* frame(int index) const { return frames_.at(std::size_t(index)).get(); }
    const std::vector<osg::ref_ptr<osg::LOD>>& lods() const { return lods_; }

private:
    Assembly assembly_;
    std::shared_ptr<Scene> scene_;
    SceneGraph graph_;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> frames_;
    std::vector<osg::ref_ptr<osg::LOD>> lods_;
};

}  // namespace gdl::viewer
