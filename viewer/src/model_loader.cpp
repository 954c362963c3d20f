#include "gdl/viewer/model_loader.hpp"

#include "gdl/imageio.hpp"
#include "gdl/session.hpp"

#include <osgDB/FileNameUtils>
#include <osgDB/Options>
#include <osgDB/ReadFile>

#include <fstream>

namespace gdl::viewer {
namespace {

bool ext_is(const std::string& path, const char* ext) {
    return osgDB::getLowerCaseFileExtension(path) == ext;
}

}  // namespace

ModelKind model_kind(const std::string& path) {
    const std::string ext = osgDB::getLowerCaseFileExtension(path);
    if (ext == "gdl") return ModelKind::Gdl;
    if (is_assembly_path(path)) return ModelKind::Assembly;
    // OSG 3.6 has no glTF reader; assimp also takes what OSG does not know.
    if (ext == "glb" || ext == "gltf" || ext == "fbx" || ext == "3mf" || ext == "x3d" ||
        ext == "off" || ext == "stl" || ext == "ply")
        return ModelKind::Assimp;
    return ModelKind::Osg;
}

LoadedModel load_model(const std::string& path, const ModelSources& sources,
                       Diagnostics* diagnostics) {
    LoadedModel out;
    out.path = path;
    LoadOptions load;
    load.include_dirs = sources.include_dirs;
    load.images = &osg_image_reader();
    switch (model_kind(path)) {
    case ModelKind::Gdl: {
        auto scene =
            std::make_shared<Scene>(load_scene(path, sources.libraries, load, diagnostics));
        SceneGraph g = build_scene_graph(scene, sources.build);
        out.node = g.root;
        out.stats = g.stats;
        out.has_lights = g.has_lights;
        break;
    }
    case ModelKind::Assembly: {
        Assembly a = read_assembly(path);
        Posture rest = rest_posture(a);
        AssemblySceneOptions options;
        options.load = load;
        out.assembly = std::make_shared<AssemblyGraph>(std::move(a), rest, options, sources.build,
                                                       diagnostics);
        out.node = out.assembly->root();
        out.stats = out.assembly->graph().stats;
        out.has_lights = out.assembly->graph().has_lights;
        break;
    }
    case ModelKind::Assimp: {
        if (!std::ifstream(path)) throw Error(path + ": cannot be opened");
        ForeignModel m = read_with_assimp(path);
        out.node = m.root;
        out.stats = m.stats;
        break;
    }
    case ModelKind::Osg: {
        if (!std::ifstream(path)) throw Error(path + ": cannot be opened");
        // OSG's OBJ reader turns a file 90 degrees about X by default (OBJ is
        // Y-up, OSG's own convention Z-up): a terrain came out as a wall. An
        // OBJ is drawn in its own axes, as gdl2gltf writes it and the
        // simulation (through assimp) reads it. Faces without normals (a
        // DEM's mesh) are lit by their own normal, as NPSGDL2 lights a
        // polygon without normals, not smoothed across edges.
        osg::ref_ptr<osgDB::Options> options =
            ext_is(path, "obj") ? new osgDB::Options("noRotation generateFacetNormals") : nullptr;
        out.node = osgDB::readRefNodeFile(path, options.get());
        if (!out.node) throw Error(path + ": no OpenSceneGraph reader could read it");
        break;
    }
    }
    out.node->setName(path);
    return out;
}

}  // namespace gdl::viewer
