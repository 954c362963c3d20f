// One entry for every model a viewer opens: NPSGDL2 (.gdl) and assemblies
// (.assembly) through the scene model and the builder, glTF through assimp,
// anything else OSG's own plugins read (OBJ, STL, PLY, .osgb, ...).
#pragma once

#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/foreign_model.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <osg/Node>

#include <memory>
#include <string>
#include <vector>

namespace gdl::viewer {

struct ModelSources {
    std::vector<std::string> libraries;     // loaded before each .gdl (not for .assembly)
    std::vector<std::string> include_dirs;  // -I
    BuildOptions build;
};

struct LoadedModel {
    std::string path;
    osg::ref_ptr<osg::Node> node;
    ModelStats stats;
    bool has_lights = false;
    std::shared_ptr<AssemblyGraph> assembly;  // .assembly inputs: pose it through this
};

enum class ModelKind { Gdl, Assembly, Assimp, Osg };
ModelKind model_kind(const std::string& path);

// Throws ParseError (file:line:col) for NPSGDL2 and assembly errors,
// gdl::Error when a file cannot be read. Warnings go to `diagnostics`.
LoadedModel load_model(const std::string& path, const ModelSources& sources,
                       Diagnostics* diagnostics = nullptr);

}  // namespace gdl::viewer
