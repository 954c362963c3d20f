// An assembly drawn from its conversion: a .glb/.gltf that `gdl2gltf
// ROBOT.assembly -o ROBOT.glb` wrote, whose node tree is the assembly's frame
// tree with every node named like its frame. Read through assimp, like any
// glTF the viewer opens, and posed like AssemblyGraph: a posture change sets
// the frames' matrices and nothing else.
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/viewer/foreign_model.hpp"

#include <osg/MatrixTransform>

#include <string>
#include <vector>

namespace gdl::viewer {

class ConvertedAssembly {
public:
    // Reads `path` and finds each of `assembly`'s frames in it. Throws
    // gdl::Error naming the file and the frame when a frame has no node, when
    // its node hangs under another frame's, or when the file does not hold
    // the frame where the assembly's rest posture puts it (the file is not a
    // conversion of this assembly).
    ConvertedAssembly(Assembly assembly, const std::string& path);

    osg::Group* root() const { return model_.root.get(); }
    const ModelStats& stats() const { return model_.stats; }
    const Assembly& assembly() const { return assembly_; }

    // Sets every frame's matrix relative to its parent.
    void set_posture(const Posture&);

private:
    Assembly assembly_;
    ForeignModel model_;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> frames_;
    // The file's numbers per assembly unit: 1 when it kept the assembly's
    // numbers, 0.01 for a glTF whose frames are metres of a centimetre one.
    double numbers_per_unit_ = 1;
};

}  // namespace gdl::viewer
