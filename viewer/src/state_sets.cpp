#include "state_sets.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/imageio.hpp"

#include <osg/BlendFunc>
#include <osg/Image>
#include <osg/Material>
#include <osg/PolygonOffset>
#include <osg/TexEnv>
#include <osg/TexGen>

#include <algorithm>
#include <cstring>
#include <iostream>

namespace gdl::viewer {
namespace {

osg::Vec4 rgba(const Vec3f& c, float a) { return {c.x(), c.y(), c.z(), a}; }

const Material& material_of(const Scene& s, const State& st) {
    static const Material defaults;  // §4's defaults, for primitives drawn before any setmaterial
    return st.material >= 0 ? s.materials[std::size_t(st.material)] : defaults;
}

osg::ref_ptr<osg::Image> to_osg_image(const Image& im) {
    static const GLenum formats[] = {GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA};
    const GLenum format = formats[std::clamp(im.components, 1, 4) - 1];
    osg::ref_ptr<osg::Image> out = new osg::Image;
    out->allocateImage(im.width, im.height, 1, format, GL_UNSIGNED_BYTE);
    // gdl::Image and osg::Image both keep row 0 at the bottom (IRIS GL's and
    // OpenGL's order), so the rows copy straight across.
    std::memcpy(out->data(), im.pixels.data(),
                std::min<std::size_t>(im.pixels.size(), out->getTotalSizeInBytes()));
    out->setInternalTextureFormat(GLint(format));
    return out;
}

osg::Texture::FilterMode min_mode(MinFilter f) {
    switch (f) {
    case MinFilter::Point: return osg::Texture::NEAREST;
    case MinFilter::Bilinear: return osg::Texture::LINEAR;
    case MinFilter::Trilinear: return osg::Texture::LINEAR_MIPMAP_LINEAR;
    }
    return osg::Texture::LINEAR;
}

osg::Texture::WrapMode wrap_mode(Wrap w) {
    return w == Wrap::Clamp ? osg::Texture::CLAMP_TO_EDGE : osg::Texture::REPEAT;
}

osg::TexEnv::Mode texenv_mode(TexEnvMode m) {
    switch (m) {
    case TexEnvMode::Modulate: return osg::TexEnv::MODULATE;
    case TexEnvMode::Decal: return osg::TexEnv::DECAL;
    case TexEnvMode::Blend: return osg::TexEnv::BLEND;
    }
    return osg::TexEnv::MODULATE;
}

osg::Plane plane(const Vec4d& p) { return osg::Plane(p.x(), p.y(), p.z(), p.w()); }

}  // namespace

osg::Vec4 StateSets::line_color(std::uint32_t state) const {
    const Material& m = material_of(scene_, scene_.states[state]);
    return rgba(m.diffuse, m.alpha);
}

osg::Texture2D* StateSets::texture(int index) {
    if (auto it = textures_.find(index); it != textures_.end()) return it->second.get();
    const Texture& t = scene_.textures[std::size_t(index)];
    osg::ref_ptr<osg::Texture2D> tex;
    try {
        tex = new osg::Texture2D(to_osg_image(osg_image_reader().read(t.path)).get());
    } catch (const Error& e) {
        // The parser read it at `deftexture`; it has gone or changed since.
        std::cerr << "gdl_viewer: warning: texture '" << t.name << "' left off: " << e.what()
                  << '\n';
    }
    if (tex) {
        tex->setName(t.name);
        tex->setFilter(osg::Texture::MIN_FILTER, min_mode(t.min_filter));
        tex->setFilter(osg::Texture::MAG_FILTER, t.mag_filter == MagFilter::Point
                                                     ? osg::Texture::NEAREST
                                                     : osg::Texture::LINEAR);
        tex->setWrap(osg::Texture::WRAP_S, wrap_mode(t.wrap_s));
        tex->setWrap(osg::Texture::WRAP_T, wrap_mode(t.wrap_t));
        // IRIS GL's texdef2d resampled to powers of two; OSG does the same
        // (its resize-NPOT hint is on by default).
    }
    textures_[index] = tex;
    return tex.get();
}

osg::StateSet* StateSets::get(const DrawState& key) {
    auto it = made_.find(key);
    if (it != made_.end()) return it->second.get();
    return (made_[key] = make(key)).get();
}

osg::StateSet* StateSets::make(const DrawState& key) {
    const State& st = scene_.states[key.state];
    const Material& m = material_of(scene_, st);
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    bool translucent = m.alpha < 1.f || key.translucent_colors;

    if (key.lines) {
        // Lines have no normals to light; they take the material's colour
        // (or their vertex colours) as drawn.
        ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    } else {
        osg::ref_ptr<osg::Material> mat = new osg::Material;
        mat->setName(m.name);
        mat->setAmbient(osg::Material::FRONT_AND_BACK, rgba(m.ambient, m.alpha));
        mat->setDiffuse(osg::Material::FRONT_AND_BACK, rgba(m.diffuse, m.alpha));
        mat->setSpecular(osg::Material::FRONT_AND_BACK, rgba(m.specular, m.alpha));
        mat->setEmission(osg::Material::FRONT_AND_BACK, rgba(m.emission, m.alpha));
        mat->setShininess(osg::Material::FRONT_AND_BACK, std::clamp(m.shininess, 0.f, 128.f));
        // IRIS GL's lmcolor: vertex colours replace the diffuse colour.
        if (key.colors) mat->setColorMode(osg::Material::DIFFUSE);
        ss->setAttributeAndModes(mat.get(), osg::StateAttribute::ON);
        ss->setMode(GL_LIGHTING, osg::StateAttribute::ON);
        ss->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    }

    if (st.textured()) {
        const TexEnv& env = scene_.texenvs[std::size_t(st.texenv)];
        if (osg::Texture2D* tex = texture(st.texture)) {
            ss->setTextureAttributeAndModes(0, tex, osg::StateAttribute::ON);
            osg::ref_ptr<osg::TexEnv> te = new osg::TexEnv(texenv_mode(env.mode));
            te->setColor({env.color.x(), env.color.y(), env.color.z(), env.color.w()});
            ss->setTextureAttribute(0, te.get());
            // DECAL keeps the fragment's alpha; MODULATE and BLEND multiply
            // the texture's alpha into it.
            if (env.mode != TexEnvMode::Decal && tex->getImage() &&
                tex->getImage()->isImageTranslucent())
                translucent = true;
            const TexGenMode gen = st.texgen.mode;
            if (options_.texgen_as_state &&
                (gen == TexGenMode::Contour || gen == TexGenMode::SphereMap)) {
                osg::ref_ptr<osg::TexGen> tg = new osg::TexGen;
                if (gen == TexGenMode::SphereMap) {
                    tg->setMode(osg::TexGen::SPHERE_MAP);
                } else {
                    // Contour planes act on the model-space position, which
                    // is what the node's (baked) vertices hold.
                    tg->setMode(osg::TexGen::OBJECT_LINEAR);
                    tg->setPlane(osg::TexGen::S, plane(st.texgen.s_plane));
                    tg->setPlane(osg::TexGen::T, plane(st.texgen.t_plane));
                }
                ss->setTextureAttributeAndModes(0, tg.get(), osg::StateAttribute::ON);
            }
        }
    }

    if (key.decal_layer > 0) {
        // Pull each layer towards the eye a little more than the one below:
        // coplanar decals win the depth test without moving any vertex.
        const float k = float(key.decal_layer);
        ss->setAttributeAndModes(new osg::PolygonOffset(-1.f * k, -4.f * k),
                                 osg::StateAttribute::ON);
    }
    if (translucent) {
        ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
                                 osg::StateAttribute::ON);
        ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
    return ss.release();
}

}  // namespace gdl::viewer
