// Lowering of lights and light models (../shared/NPSGDL2.md §6).
#include "lower.hpp"

namespace gdl::detail {

void Lowerer::lower(const ast::DefLight& c) {
    Light l;
    l.name = c.name.text;
    bool seen[4] = {};
    static const char* words[] = {"lcolor", "position", "spotdirection", "spotlight"};
    for (const auto& p : c.props) {
        if (seen[int(p.key)])
            error(p.offset(),
                  std::string("'") + words[int(p.key)] + "' given twice in light '" + l.name + "'");
        seen[int(p.key)] = true;
        const auto& v = p.values;
        switch (p.key) {
        case ast::LightKey::LColor:
            check_range(v, p.offset(), 1, 0, 1, "light colour components");
            l.color = {float(v[0]), float(v[1]), float(v[2])};
            break;
        case ast::LightKey::Position: l.position = {v[0], v[1], v[2], v[3]}; break;
        case ast::LightKey::SpotDirection: l.spot_direction = Vec3d(v[0], v[1], v[2]); break;
        case ast::LightKey::SpotLight:
            check_range({v[0]}, p.offset(), 1, 0, 128, "spotlight exponent");
            check_range({v[1]}, p.offset(), 2, 0, 180, "spotlight spread");
            l.spot_exponent = float(v[0]);
            l.spot_spread = float(v[1]);
            break;
        }
    }
    for (int k = 0; k < 2; ++k)
        if (!seen[k])
            error(c.offset(), std::string("light '") + l.name + "' needs '" + words[k] + "'");
    define(s_.scene.lights, s_.lights, c.name, "light", std::move(l));
}

void Lowerer::lower(const ast::SetLight& c) {
    // A light is placed by the matrix current where it is bound, as lmbind did.
    Light l = s_.scene.lights[std::size_t(lookup(s_.lights, c.name, "light"))];
    const RowMat4& m = stack_.current();
    Eigen::RowVector4d p = l.position.transpose();
    if (l.position.w() == 0) {
        Eigen::RowVector3d d = p.head<3>() * stack_.normal_matrix();
        l.position = {d.x(), d.y(), d.z(), 0};
    } else {
        l.position = (p * m).transpose();
    }
    if (l.spot_direction) {
        Eigen::RowVector3d d = l.spot_direction->transpose() * m.topLeftCorner<3, 3>();
        l.spot_direction = d.transpose();
    }
    node().lights.push_back(int(s_.scene.lights.size()));
    s_.scene.lights.push_back(std::move(l));
}

void Lowerer::lower(const ast::DefLModel& c) {
    LightModel lm;
    lm.name = c.name.text;
    bool seen[4] = {};
    static const char* words[] = {"ambient", "localviewer", "twoside", "attenuation"};
    for (const auto& p : c.props) {
        if (seen[int(p.key)])
            error(p.offset(), std::string("'") + words[int(p.key)] +
                                  "' given twice in light model '" + lm.name + "'");
        seen[int(p.key)] = true;
        const auto& v = p.values;
        switch (p.key) {
        case ast::LModelKey::Ambient:
            check_range(v, p.offset(), 1, 0, 1, "ambient components");
            lm.ambient = {float(v[0]), float(v[1]), float(v[2])};
            break;
        case ast::LModelKey::LocalViewer:
        case ast::LModelKey::TwoSide:
            if (v[0] != 0 && v[0] != 1)
                error(token_offset(p.offset(), 1),
                      std::string("'") + words[int(p.key)] + "' takes 0 or 1");
            (p.key == ast::LModelKey::TwoSide ? lm.two_side : lm.local_viewer) = v[0] == 1;
            break;
        case ast::LModelKey::Attenuation:
            check_range(v, p.offset(), 1, 0, 1e30, "attenuation factors");
            lm.attenuation_constant = float(v[0]);
            lm.attenuation_linear = float(v[1]);
            break;
        }
    }
    define(s_.scene.light_models, s_.light_models, c.name, "light model", std::move(lm));
}

void Lowerer::lower(const ast::SetLModel& c) {
    node().light_model = lookup(s_.light_models, c.name, "light model");
}

}  // namespace gdl::detail
