#include "gdl/viewer/model_loader.hpp"

#include "gdl/imageio.hpp"
#include "gdl/session.hpp"

#include <osgDB/FileNameUtils>
#include <osgDB/ReadFile>

#include <fstream>

namespace gdl::viewer {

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
        out.node = osgDB::readRefNodeFile(path);
        if (!out.node) throw Error(path + ": no OpenSceneGraph reader could read it");
        break;
    }
    }
    out.node->setName(path);
    return out;
}

}  // namespace gdl::viewer
