// Models that are not NPSGDL2: glTF (.glb/.gltf, which OSG 3.6 cannot read),
// and whatever else assimp imports, converted to an OSG graph that looks like
// the builder's (a MatrixTransform per node, named like it, so a converted
// assembly's frames can still be found and posed by name).
#pragma once

#include "gdl/viewer/scene_graph.hpp"

#include <osg/Group>
#include <osg/MatrixTransform>

#include <map>
#include <string>

namespace gdl::viewer {

struct ForeignModel {
    osg::ref_ptr<osg::Group> root;
    ModelStats stats;
    // Every named node (a gdl2gltf assembly's frames: "body", "leg1.knee", ...).
    std::map<std::string, osg::ref_ptr<osg::MatrixTransform>> nodes;
    // Centimetres (the viewer's unit, the models') per number of the file:
    // 100 for a glTF in metres, 1 for a file whose numbers are taken as
    // written (gdl/length_unit.hpp, model_file_scale). The root scales by it.
    double scale = 1;
};

// Reads `path` with assimp, scaled to centimetres. Throws gdl::Error with
// assimp's reason when the file cannot be read or holds no scene.
ForeignModel read_with_assimp(const std::string& path);

}  // namespace gdl::viewer
