// assimp -> OSG. Materials map back onto fixed-function state the way the
// converters mapped NPSGDL2 onto glTF (converters/README.md): base colour is
// the diffuse colour, unlit is lighting off, BLEND is alpha blending.
#include "gdl/viewer/foreign_model.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/length_unit.hpp"

#include <assimp/GltfMaterial.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <osg/BlendFunc>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/Texture2D>
#include <osgDB/FileNameUtils>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace gdl::viewer {
namespace {

osg::Matrixd to_osg(const aiMatrix4x4& m) {
    // assimp: row-major, column vectors; OSG: row vectors. Transpose.
    return osg::Matrixd(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3,
                        m.a4, m.b4, m.c4, m.d4);
}

osg::Vec4 color_of(const aiMaterial& m, const char* key, unsigned type, unsigned index,
                   osg::Vec4 fallback) {
    aiColor4D c;
    if (m.Get(key, type, index, c) == AI_SUCCESS) return {c.r, c.g, c.b, c.a};
    return fallback;
}

// What gdl2gltf keeps of an NPSGDL2 material that glTF has no field for, in
// the material's extras.gdl (converters/README.md): IRIS GL's ambient and
// specular colours and shininess. assimp does not import extras, so a
// conversion would light brighter and shinier than its source; they are read
// back from the file's JSON. Anything unexpected there means no extras.
struct GdlPhong {
    std::array<float, 3> ambient{}, specular{};
    float shininess = 0;
};

std::string gltf_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[20] = {};
    if (!in.read(header, sizeof header) || std::memcmp(header, "glTF", 4) != 0) {
        in.clear();  // .gltf: the whole file is the JSON
        in.seekg(0);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    // .glb: a 12-byte header, then the JSON chunk (little-endian length, "JSON").
    std::uint32_t length = 0;
    std::memcpy(&length, header + 12, 4);
    std::error_code size_error;
    const std::uintmax_t size = std::filesystem::file_size(path, size_error);
    if (std::memcmp(header + 16, "JSON", 4) != 0 || size_error || length > size - 20) return {};
    std::string json(length, '\0');
    if (!in.read(json.data(), std::streamsize(length))) return {};
    return json;
}

// By material name: assimp does not keep glTF's material order. A name two
// materials share is left out.
std::map<std::string, std::optional<GdlPhong>> gdl_materials(const std::string& path) {
    std::map<std::string, std::optional<GdlPhong>> out;
    const std::string ext = osgDB::getLowerCaseFileExtension(path);
    if (ext != "glb" && ext != "gltf") return out;
    const nlohmann::json doc = nlohmann::json::parse(gltf_json(path), nullptr, false);
    if (!doc.is_object() || !doc.contains("materials") || !doc["materials"].is_array()) return out;
    for (const nlohmann::json& m : doc["materials"]) {
        if (!m.is_object() || !m.contains("name") || !m["name"].is_string()) continue;
        const std::string name = m["name"].get<std::string>();
        const bool repeated = out.count(name) > 0;
        std::optional<GdlPhong>& entry = out[name];
        entry.reset();
        if (repeated) continue;
        const nlohmann::json* gdl = nullptr;
        if (m.is_object() && m.contains("extras") && m["extras"].is_object() &&
            m["extras"].contains("gdl"))
            gdl = &m["extras"]["gdl"];
        if (gdl == nullptr || !gdl->is_object()) continue;
        auto color = [&](const char* key, std::array<float, 3>& c) {
            const auto it = gdl->find(key);
            if (it == gdl->end() || !it->is_array() || it->size() != 3) return false;
            for (std::size_t i = 0; i < 3; ++i) {
                if (!(*it)[i].is_number()) return false;
                c[i] = (*it)[i].get<float>();
            }
            return true;
        };
        GdlPhong p;
        const auto shininess = gdl->find("shininess");
        if (color("ambient", p.ambient) && color("specular", p.specular) &&
            shininess != gdl->end() && shininess->is_number()) {
            p.shininess = shininess->get<float>();
            entry = p;
        }
    }
    return out;
}

class Converter {
public:
    // `plain`: a format that holds no materials (STL, PLY, OFF), whose
    // reader's stand-in (PLY's: white, ambient 1) would wash the model out.
    Converter(const aiScene& s, std::string dir,
              std::map<std::string, std::optional<GdlPhong>> phong, bool plain)
        : s_(s), dir_(std::move(dir)), phong_(std::move(phong)), plain_(plain) {}

    ForeignModel run() {
        out_.root = new osg::Group;
        out_.root->addChild(node(*s_.mRootNode));
        return std::move(out_);
    }

private:
    osg::Node* node(const aiNode& n) {
        osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(to_osg(n.mTransformation));
        t->setName(n.mName.C_Str());
        if (n.mName.length > 0) out_.nodes[n.mName.C_Str()] = t;
        if (n.mNumMeshes > 0) {
            osg::ref_ptr<osg::Geode> g = new osg::Geode;
            g->setName(n.mName.C_Str());
            for (unsigned i = 0; i < n.mNumMeshes; ++i)
                if (osg::Geometry* geom = mesh(n.mMeshes[i])) g->addDrawable(geom);
            t->addChild(g.get());
        }
        for (unsigned i = 0; i < n.mNumChildren; ++i) t->addChild(node(*n.mChildren[i]));
        return t.release();
    }

    osg::Geometry* mesh(unsigned index) {
        const aiMesh& m = *s_.mMeshes[index];
        osg::ref_ptr<osg::Geometry> geom = new osg::Geometry;
        geom->setName(m.mName.C_Str());
        geom->setUseDisplayList(false);
        geom->setUseVertexBufferObjects(true);
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(m.mNumVertices);
        for (unsigned i = 0; i < m.mNumVertices; ++i)
            (*v)[i].set(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
        geom->setVertexArray(v.get());
        if (m.mNormals) {
            osg::ref_ptr<osg::Vec3Array> nv = new osg::Vec3Array(m.mNumVertices);
            for (unsigned i = 0; i < m.mNumVertices; ++i)
                (*nv)[i].set(m.mNormals[i].x, m.mNormals[i].y, m.mNormals[i].z);
            geom->setNormalArray(nv.get(), osg::Array::BIND_PER_VERTEX);
        }
        if (m.mTextureCoords[0]) {
            // assimp hands glTF's top-down v back bottom-up, as OSG images are.
            osg::ref_ptr<osg::Vec2Array> tv = new osg::Vec2Array(m.mNumVertices);
            for (unsigned i = 0; i < m.mNumVertices; ++i)
                (*tv)[i].set(m.mTextureCoords[0][i].x, m.mTextureCoords[0][i].y);
            geom->setTexCoordArray(0, tv.get(), osg::Array::BIND_PER_VERTEX);
        }
        bool translucent_colors = false;
        if (m.mColors[0]) {
            osg::ref_ptr<osg::Vec4Array> cv = new osg::Vec4Array(m.mNumVertices);
            for (unsigned i = 0; i < m.mNumVertices; ++i) {
                const aiColor4D& c = m.mColors[0][i];
                (*cv)[i].set(c.r, c.g, c.b, c.a);
                translucent_colors |= c.a < 1.f;
            }
            geom->setColorArray(cv.get(), osg::Array::BIND_PER_VERTEX);
        }
        osg::ref_ptr<osg::DrawElementsUInt> tris = new osg::DrawElementsUInt(GL_TRIANGLES);
        osg::ref_ptr<osg::DrawElementsUInt> lines = new osg::DrawElementsUInt(GL_LINES);
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices == 3) {
                tris->insert(tris->end(), face.mIndices, face.mIndices + 3);
            } else if (face.mNumIndices == 2) {
                lines->insert(lines->end(), face.mIndices, face.mIndices + 2);
            }
        }
        out_.stats.vertices += m.mNumVertices;
        out_.stats.triangles += tris->size() / 3;
        out_.stats.line_segments += lines->size() / 2;
        if (!tris->empty()) geom->addPrimitiveSet(tris.get());
        if (!lines->empty()) geom->addPrimitiveSet(lines.get());
        if (tris->empty() && lines->empty()) return nullptr;
        ++out_.stats.groups;
        geom->setStateSet(
            state(m.mMaterialIndex, m.mColors[0] != nullptr, translucent_colors, tris->empty()));
        return geom.release();
    }

    osg::StateSet* state(unsigned index, bool colors, bool translucent_colors, bool lines_only) {
        const auto key = std::make_tuple(index, colors, translucent_colors, lines_only);
        if (auto it = states_.find(key); it != states_.end()) return it->second.get();
        const aiMaterial& m = *s_.mMaterials[index];
        osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
        osg::Vec4 diffuse = color_of(m, AI_MATKEY_COLOR_DIFFUSE, {0.8f, 0.8f, 0.8f, 1.f});
        diffuse = color_of(m, AI_MATKEY_BASE_COLOR, diffuse);
        float opacity = 1.f;
        if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 1.f) diffuse.a() = opacity;
        aiString alpha_mode;
        const bool blend = diffuse.a() < 1.f || translucent_colors ||
                           (m.Get(AI_MATKEY_GLTF_ALPHAMODE, alpha_mode) == AI_SUCCESS &&
                            std::string(alpha_mode.C_Str()) == "BLEND");
        int shading = aiShadingMode_Phong;
        m.Get(AI_MATKEY_SHADING_MODEL, shading);
        osg::ref_ptr<osg::Material> mat = new osg::Material;
        mat->setName(m.GetName().C_Str());
        mat->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
        mat->setAmbient(osg::Material::FRONT_AND_BACK,
                        color_of(m, AI_MATKEY_COLOR_AMBIENT, diffuse));
        mat->setSpecular(osg::Material::FRONT_AND_BACK,
                         color_of(m, AI_MATKEY_COLOR_SPECULAR, {0, 0, 0, 1}));
        mat->setEmission(osg::Material::FRONT_AND_BACK,
                         color_of(m, AI_MATKEY_COLOR_EMISSIVE, {0, 0, 0, 1}));
        float shininess = 0.f;
        if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS)
            mat->setShininess(osg::Material::FRONT_AND_BACK, std::min(shininess, 128.f));
        if (auto it = phong_.find(m.GetName().C_Str()); it != phong_.end() && it->second) {
            const GdlPhong& p = *it->second;
            mat->setAmbient(osg::Material::FRONT_AND_BACK,
                            {p.ambient[0], p.ambient[1], p.ambient[2], diffuse.a()});
            mat->setSpecular(osg::Material::FRONT_AND_BACK,
                             {p.specular[0], p.specular[1], p.specular[2], diffuse.a()});
            mat->setShininess(osg::Material::FRONT_AND_BACK, std::clamp(p.shininess, 0.f, 128.f));
        }
        if (plain_) {  // OBJ's default look: a mid grey, lit
            mat->setDiffuse(osg::Material::FRONT_AND_BACK, {0.6f, 0.6f, 0.6f, 1.f});
            mat->setAmbient(osg::Material::FRONT_AND_BACK, {0.2f, 0.2f, 0.2f, 1.f});
            mat->setSpecular(osg::Material::FRONT_AND_BACK, {0, 0, 0, 1});
            mat->setEmission(osg::Material::FRONT_AND_BACK, {0, 0, 0, 1});
        }
        if (colors) mat->setColorMode(osg::Material::DIFFUSE);
        ss->setAttributeAndModes(mat.get(), osg::StateAttribute::ON);
        const bool unlit = lines_only || shading == aiShadingMode_NoShading;
        ss->setMode(GL_LIGHTING, unlit ? osg::StateAttribute::OFF : osg::StateAttribute::ON);
        ss->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
        if (osg::Texture2D* tex = texture(m))
            ss->setTextureAttributeAndModes(0, tex, osg::StateAttribute::ON);
        if (blend) {
            ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
            ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
        }
        states_[key] = ss;
        return ss.get();
    }

    osg::Texture2D* texture(const aiMaterial& m) {
        aiString path;
        if (m.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
            m.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS)
            return nullptr;
        const std::string name = path.C_Str();
        if (auto it = textures_.find(name); it != textures_.end()) return it->second.get();
        osg::ref_ptr<osg::Image> image;
        if (const aiTexture* t = s_.GetEmbeddedTexture(path.C_Str())) {
            if (t->mHeight == 0) {  // compressed: mWidth bytes of a PNG or JPEG file
                std::string ext = t->achFormatHint;
                if (ext == "jpeg") ext = "jpg";
                if (osgDB::ReaderWriter* rw =
                        osgDB::Registry::instance()->getReaderWriterForExtension(ext)) {
                    std::istringstream in(
                        std::string(reinterpret_cast<const char*>(t->pcData), t->mWidth));
                    image = rw->readImage(in).takeImage();
                }
            }
        } else {
            image = osgDB::readRefImageFile(osgDB::concatPaths(dir_, name));
        }
        osg::ref_ptr<osg::Texture2D> tex;
        if (image) {
            tex = new osg::Texture2D(image.get());
            tex->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
            tex->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
            tex->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
        }
        textures_[name] = tex;
        return tex.get();
    }

    const aiScene& s_;
    std::string dir_;
    std::map<std::string, std::optional<GdlPhong>> phong_;  // by material name
    bool plain_ = false;
    ForeignModel out_;
    std::map<std::tuple<unsigned, bool, bool, bool>, osg::ref_ptr<osg::StateSet>> states_;
    std::map<std::string, osg::ref_ptr<osg::Texture2D>> textures_;
};

}  // namespace

ForeignModel read_with_assimp(const std::string& path) {
    Assimp::Importer importer;
    // Flat normals where the file has none: glTF leaves them out of flat
    // facets and tells readers to compute them (gdl2gltf does so). An STL
    // facet's normal is a hint many writers leave at 0 0 0: it is computed
    // from the facet's winding, as STL readers do.
    const std::string ext = osgDB::getLowerCaseFileExtension(path);
    const unsigned flags = aiProcess_Triangulate | aiProcess_GenNormals |
                           (ext == "stl" ? unsigned(aiProcess_ForceGenNormals) : 0u);
    const aiScene* s = importer.ReadFile(path, flags);
    if (!s || !s->mRootNode) throw Error(path + ": " + importer.GetErrorString());
    const bool plain = ext == "stl" || ext == "ply" || ext == "off";
    ForeignModel m = Converter(*s, osgDB::getFilePath(path), gdl_materials(path), plain).run();
    m.root->setName(path);
    m.scale = model_file_scale(path, 0.01);
    if (m.scale != 1) {  // a glTF in metres, drawn in the models' centimetres
        osg::ref_ptr<osg::MatrixTransform> to_cm =
            new osg::MatrixTransform(osg::Matrixd::scale(m.scale, m.scale, m.scale));
        to_cm->getOrCreateStateSet()->setMode(GL_RESCALE_NORMAL, osg::StateAttribute::ON);
        for (unsigned c = 0; c < m.root->getNumChildren(); ++c)
            to_cm->addChild(m.root->getChild(c));
        m.root->removeChildren(0, m.root->getNumChildren());
        m.root->addChild(to_cm);
    }
    return m;
}

}  // namespace gdl::viewer
