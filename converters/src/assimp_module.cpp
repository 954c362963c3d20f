// The module libgdl_assimp_writer.so: the export model as an aiScene (one
// aiMesh per primitive, one aiNode per GDL file or unit), handed to
// Assimp::Exporter. write_with_assimp (assimp_writer.cpp) loads it the first
// time an assimp format is written (gdl/runtime_module.hpp), so that gdl2gltf
// starts without assimp's libraries.
#include "assimp_module.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

namespace gdl {
namespace {

const char* assimp_format_id(OutputFormat f) {
    switch (f) {
    case OutputFormat::Fbx: return "fbx";  // binary FBX
    case OutputFormat::Collada: return "collada";
    case OutputFormat::Stl: return "stlb";  // binary STL
    case OutputFormat::Ply: return "plyb";  // binary PLY
    case OutputFormat::ThreeMf: return "3mf";
    case OutputFormat::X3d: return "x3d";
    default: return nullptr;
    }
}

// Formats that hold only triangles: line primitives are left out of them.
bool triangles_only(OutputFormat f) {
    return f == OutputFormat::Stl || f == OutputFormat::ThreeMf || f == OutputFormat::Ply;
}

aiMatrix4x4 to_ai(const Mat4d& m) {
    return aiMatrix4x4(float(m(0, 0)), float(m(0, 1)), float(m(0, 2)), float(m(0, 3)),
                       float(m(1, 0)), float(m(1, 1)), float(m(1, 2)), float(m(1, 3)),
                       float(m(2, 0)), float(m(2, 1)), float(m(2, 2)), float(m(2, 3)),
                       float(m(3, 0)), float(m(3, 1)), float(m(3, 2)), float(m(3, 3)));
}

aiMaterial* to_ai(const ExportMaterial& m, const std::string& texture_file) {
    auto* mat = new aiMaterial;
    aiString name(m.name);
    mat->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor3D kd = m.vertex_colors
                             ? aiColor3D(1, 1, 1)
                             : aiColor3D(m.base_color.x(), m.base_color.y(), m.base_color.z());
    const aiColor3D ka(m.ambient.x(), m.ambient.y(), m.ambient.z());
    const aiColor3D ks(m.specular.x(), m.specular.y(), m.specular.z());
    const aiColor3D ke(m.emissive.x(), m.emissive.y(), m.emissive.z());
    mat->AddProperty(&kd, 1, AI_MATKEY_COLOR_DIFFUSE);
    mat->AddProperty(&ka, 1, AI_MATKEY_COLOR_AMBIENT);
    mat->AddProperty(&ks, 1, AI_MATKEY_COLOR_SPECULAR);
    mat->AddProperty(&ke, 1, AI_MATKEY_COLOR_EMISSIVE);
    const float opacity = m.base_color.w();
    mat->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
    mat->AddProperty(&m.shininess, 1, AI_MATKEY_SHININESS);
    const int shading =
        m.shading == ShadingModel::Unlit ? aiShadingMode_NoShading : aiShadingMode_Phong;
    mat->AddProperty(&shading, 1, AI_MATKEY_SHADING_MODEL);
    if (!texture_file.empty()) {
        aiString file(texture_file);
        mat->AddProperty(&file, AI_MATKEY_TEXTURE_DIFFUSE(0));
    }
    return mat;
}

// assimp 5.2's binary PLY writer declares vertex colours as bytes but writes
// floats (its own reader then rejects the file): PLY gets no vertex colours.
bool writes_vertex_colors(OutputFormat f) { return f != OutputFormat::Ply; }

// Formats whose assimp writers ignore node transforms (STL, PLY and 3MF write
// meshes as they stand): the transforms are baked into the vertices first.
bool bakes_transforms(OutputFormat f) {
    return f == OutputFormat::Stl || f == OutputFormat::Ply || f == OutputFormat::ThreeMf;
}

aiMesh* to_ai(const AssimpVertices& vertices, const ExportNode& n, const ExportPrimitive& p,
              bool colors) {
    auto* mesh = new aiMesh;
    mesh->mName = aiString(n.name);
    mesh->mMaterialIndex = p.material;
    mesh->mPrimitiveTypes = p.lines ? aiPrimitiveType_LINE : aiPrimitiveType_TRIANGLE;
    const auto count = unsigned(p.vertices.size());
    mesh->mNumVertices = count;
    mesh->mVertices = new aiVector3D[count];
    if (p.normals) mesh->mNormals = new aiVector3D[count];
    if (p.texcoords) {
        mesh->mTextureCoords[0] = new aiVector3D[count];
        mesh->mNumUVComponents[0] = 2;
    }
    colors = colors && p.colors;
    if (colors) mesh->mColors[0] = new aiColor4D[count];
    for (unsigned i = 0; i < count; ++i) {
        const Vec3f v = vertices.position(n, p, i);
        mesh->mVertices[i] = aiVector3D(v.x(), v.y(), v.z());
        if (p.normals) {
            const Vec3f nv = vertices.normal(n, p, i);
            mesh->mNormals[i] = aiVector3D(nv.x(), nv.y(), nv.z());
        }
        if (p.texcoords) {
            const Vec2f t = vertices.st(n, p, i);  // assimp's v is bottom-up, like GL's t
            mesh->mTextureCoords[0][i] = aiVector3D(t.x(), t.y(), 0);
        }
        if (colors) {
            const Vec4f c = vertices.color(n, p, i);
            mesh->mColors[0][i] = aiColor4D(c.x(), c.y(), c.z(), c.w());
        }
    }
    const unsigned per = p.lines ? 2 : 3;
    mesh->mNumFaces = unsigned(p.indices.size() / per);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        aiFace& face = mesh->mFaces[f];
        face.mNumIndices = per;
        face.mIndices = new unsigned[per];
        for (unsigned j = 0; j < per; ++j) face.mIndices[j] = p.indices[f * per + j];
    }
    return mesh;
}

void export_scene(const AssimpExport& job) {
    const ExportModel& model = *job.model;
    const AssimpVertices& vertices = *job.vertices;
    const std::map<int, std::string>& image_files = *job.image_files;
    const OutputFormat format = job.format;
    const char* id = assimp_format_id(format);
    if (!id) throw std::runtime_error("not an assimp format");
    auto scene = std::make_unique<aiScene>();
    // assimp wants at least one material even for a scene without meshes.
    const std::size_t material_count = std::max<std::size_t>(1, model.materials.size());
    scene->mNumMaterials = unsigned(material_count);
    scene->mMaterials = new aiMaterial*[material_count];
    if (model.materials.empty()) scene->mMaterials[0] = to_ai(ExportMaterial{}, "");
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const ExportMaterial& m = model.materials[i];
        scene->mMaterials[i] = to_ai(m, m.image >= 0 ? image_files.at(m.image) : "");
    }

    std::vector<aiMesh*> meshes;
    std::vector<aiNode*> nodes(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const ExportNode& n = model.nodes[i];
        auto* node = new aiNode(n.name);
        node->mTransformation = to_ai(n.transform);
        std::vector<unsigned> mine;
        for (const ExportPrimitive& p : n.primitives) {
            if (p.lines && triangles_only(format)) continue;
            mine.push_back(unsigned(meshes.size()));
            meshes.push_back(to_ai(vertices, n, p, writes_vertex_colors(format)));
        }
        if (!mine.empty()) {
            node->mNumMeshes = unsigned(mine.size());
            node->mMeshes = new unsigned[mine.size()];
            std::copy(mine.begin(), mine.end(), node->mMeshes);
        }
        nodes[i] = node;
    }
    auto link = [](aiNode* parent, const std::vector<aiNode*>& children) {
        if (children.empty()) return;
        parent->mNumChildren = unsigned(children.size());
        parent->mChildren = new aiNode*[children.size()];
        for (std::size_t c = 0; c < children.size(); ++c) {
            parent->mChildren[c] = children[c];
            children[c]->mParent = parent;
        }
    };
    // Several exporters (3MF, STL) only look at the root's meshes or its
    // direct children, so the model always hangs under a root of its own.
    scene->mRootNode = new aiNode("scene");
    if (format == OutputFormat::ThreeMf) {
        // 3MF writes the root's children only: every node becomes one, placed
        // by its world transform.
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            nodes[i]->mTransformation = to_ai(vertices.world_transform(model.nodes[i]));
        link(scene->mRootNode, nodes);
    } else {
        for (std::size_t i = 0; i < model.nodes.size(); ++i) {
            std::vector<aiNode*> children;
            for (std::uint32_t c : model.nodes[i].children) children.push_back(nodes[c]);
            link(nodes[i], children);
        }
        std::vector<aiNode*> roots;
        for (std::uint32_t r : model.roots) roots.push_back(nodes[r]);
        link(scene->mRootNode, roots);
    }
    scene->mNumMeshes = unsigned(meshes.size());
    if (!meshes.empty()) {
        scene->mMeshes = new aiMesh*[meshes.size()];
        std::copy(meshes.begin(), meshes.end(), scene->mMeshes);
    }

    Assimp::Exporter exporter;
    const unsigned steps = bakes_transforms(format) ? unsigned(aiProcess_PreTransformVertices) : 0u;
    if (exporter.Export(scene.get(), id, job.file, steps) != AI_SUCCESS)
        throw std::runtime_error(exporter.GetErrorString());
}

}  // namespace
}  // namespace gdl

extern "C" __attribute__((visibility("default"))) bool gdl_assimp_export(
    const gdl::AssimpExport* job, std::string* why) {
    try {
        gdl::export_scene(*job);
        why->clear();
    } catch (const std::exception& e) {
        *why = e.what();
        if (why->empty()) *why = "the export failed";
    }
    return why->empty();
}
