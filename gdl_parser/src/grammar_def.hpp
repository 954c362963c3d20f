// The NPSGDL2 grammar (../shared/NPSGDL2.md). Included by grammar.cpp only.
//
// Every command starts with a committing keyword; what follows it is an
// expectation (`>`), so a bad argument is reported where it stands ("expected
// a number, found 'setcolor'") rather than as "no command matched".
// Primitives and `rotate` are custom parsers: a primitive's layout depends on
// its header (count and layout words), and X3 has no lazy repeat.
#pragma once

#include "ast.hpp"
#include "ast_adapted.hpp"
#include "error_handler.hpp"
#include "grammar.hpp"
#include "primitive_parser.hpp"
#include "source.hpp"
#include "tokens.hpp"

#include <boost/spirit/home/x3.hpp>

namespace gdl::parser {

using x3::attr;
using x3::expect;
using x3::repeat;

constexpr primitive_parser primitive_body{};
constexpr rotate_args_parser rotate_args{};

// ---- rule IDs ---------------------------------------------------------------

struct command_class : report_expectation {};
#define GDL_RULE_ID(id) \
    struct id : annotate_offsets {};
GDL_RULE_ID(primitive_class)
GDL_RULE_ID(pushmatrix_class)
GDL_RULE_ID(popmatrix_class)
GDL_RULE_ID(localmatrix_class)
GDL_RULE_ID(translate_class)
GDL_RULE_ID(scale_class)
GDL_RULE_ID(rotate_class)
GDL_RULE_ID(loadmatrix_class)
GDL_RULE_ID(setcolor_class)
GDL_RULE_ID(material_prop_class)
GDL_RULE_ID(defmaterial_class)
GDL_RULE_ID(setmaterial_class)
GDL_RULE_ID(texture_prop_class)
GDL_RULE_ID(deftexture_class)
GDL_RULE_ID(settexture_class)
GDL_RULE_ID(deftexenv_class)
GDL_RULE_ID(settexenv_class)
GDL_RULE_ID(texgen_class)
GDL_RULE_ID(loadunit_class)
GDL_RULE_ID(bounds_class)
GDL_RULE_ID(origin_class)
GDL_RULE_ID(light_prop_class)
GDL_RULE_ID(deflight_class)
GDL_RULE_ID(setlight_class)
GDL_RULE_ID(lmodel_prop_class)
GDL_RULE_ID(deflmodel_class)
GDL_RULE_ID(setlmodel_class)
GDL_RULE_ID(begindecal_class)
GDL_RULE_ID(enddecal_class)
#undef GDL_RULE_ID

// ---- rules ------------------------------------------------------------------

x3::rule<primitive_class, ast::Primitive> const primitive_cmd = "a primitive";
x3::rule<pushmatrix_class, ast::PushMatrix> const pushmatrix_cmd = "pushmatrix";
x3::rule<popmatrix_class, ast::PopMatrix> const popmatrix_cmd = "popmatrix";
x3::rule<localmatrix_class, ast::LocalMatrix> const localmatrix_cmd = "localmatrix";
x3::rule<translate_class, ast::Translate> const translate_cmd = "translate";
x3::rule<scale_class, ast::Scale> const scale_cmd = "scale";
x3::rule<rotate_class, ast::Rotate> const rotate_cmd = "rotate";
x3::rule<loadmatrix_class, ast::LoadMatrix> const loadmatrix_cmd = "loadmatrix";
x3::rule<setcolor_class, ast::SetColor> const setcolor_cmd = "setcolor";
x3::rule<material_prop_class, ast::MaterialProp> const material_prop = "a material property";
x3::rule<defmaterial_class, ast::DefMaterial> const defmaterial_cmd = "defmaterial";
x3::rule<setmaterial_class, ast::SetMaterial> const setmaterial_cmd = "setmaterial";
x3::rule<texture_prop_class, ast::TextureProp> const texture_prop = "a texture property";
x3::rule<deftexture_class, ast::DefTexture> const deftexture_cmd = "deftexture";
x3::rule<settexture_class, ast::SetTexture> const settexture_cmd = "settexture";
x3::rule<deftexenv_class, ast::DefTexEnv> const deftexenv_cmd = "deftexenv";
x3::rule<settexenv_class, ast::SetTexEnv> const settexenv_cmd = "settexenv";
x3::rule<texgen_class, ast::TexGen> const texgen_cmd = "texgen";
x3::rule<loadunit_class, ast::LoadUnit> const loadunit_cmd = "loadunit";
x3::rule<bounds_class, ast::Bounds> const bounds_cmd = "bounds";
x3::rule<origin_class, ast::Origin> const origin_cmd = "origin";
x3::rule<light_prop_class, ast::LightProp> const light_prop = "a light property";
x3::rule<deflight_class, ast::DefLight> const deflight_cmd = "deflight";
x3::rule<setlight_class, ast::SetLight> const setlight_cmd = "setlight";
x3::rule<lmodel_prop_class, ast::LModelProp> const lmodel_prop = "a light model property";
x3::rule<deflmodel_class, ast::DefLModel> const deflmodel_cmd = "deflmodel";
x3::rule<setlmodel_class, ast::SetLModel> const setlmodel_cmd = "setlmodel";
x3::rule<begindecal_class, ast::BeginDecal> const begindecal_cmd = "begindecal";
x3::rule<enddecal_class, ast::EndDecal> const enddecal_cmd = "enddecal";
command_type const command = "a command";

// Named ends of the definition blocks, so that a misspelt property reads
// "expected a material property or 'defend', found 'ambiant'".
x3::rule<class end_material> const end_material =
    "a material property (emission, ambient, diffuse, specular, shininess, alpha) or 'defend'";
x3::rule<class end_texture> const end_texture =
    "a texture property (minfilter, magfilter, wrap, wraps, wrapt) or 'defend'";
x3::rule<class end_texenv> const end_texenv = "'color' or 'defend'";
x3::rule<class end_light> const end_light =
    "a light property (lcolor, position, spotdirection, spotlight) or 'defend'";
x3::rule<class end_lmodel> const end_lmodel =
    "a light model property (ambient, localviewer, twoside, attenuation) or 'defend'";
x3::rule<class texgen_mode, ast::TexGen> const texgen_mode =
    "a texgen mode (linear, contour, spheremap or off)";
x3::rule<class texenv_mode, std::string> const texenv_mode =
    "a texture environment mode (modulate, decal or blend)";

auto numbers = [](int n) { return repeat(n)[expect[number]]; };
auto const no_numbers = attr(std::vector<double>{});

// ---- definitions ------------------------------------------------------------

auto const primitive_cmd_def = primitive_body;
auto const pushmatrix_cmd_def = kw("pushmatrix") >> attr(ast::PushMatrix{});
auto const popmatrix_cmd_def = kw("popmatrix") >> attr(ast::PopMatrix{});
auto const localmatrix_cmd_def = kw("localmatrix") >> attr(ast::LocalMatrix{});
auto const translate_cmd_def = kw("translate") > number > number > number;
auto const scale_cmd_def = kw("scale") > number > number > number;
auto const rotate_cmd_def = kw("rotate") > rotate_args;
auto const loadmatrix_cmd_def = kw("loadmatrix") > numbers(16);
auto const setcolor_cmd_def = kw("setcolor") > number > number > number > -number;

using MK = ast::MaterialKey;
auto const material_prop_def = ((attr(MK::Emission) >> kw("emission")) > numbers(3)) |
                               ((attr(MK::Ambient) >> kw("ambient")) > numbers(3)) |
                               ((attr(MK::Diffuse) >> kw("diffuse")) > numbers(3)) |
                               ((attr(MK::Specular) >> kw("specular")) > numbers(3)) |
                               ((attr(MK::Shininess) >> kw("shininess")) > numbers(1)) |
                               ((attr(MK::Alpha) >> kw("alpha")) > numbers(1));
auto const end_material_def = kw("defend");
auto const defmaterial_cmd_def = kw("defmaterial") > name > *material_prop > end_material;
auto const setmaterial_cmd_def = kw("setmaterial") > name;

using TK = ast::TextureKey;
auto const min_filter = word_choice_parser{
    {}, {"point", "bilinear", "trilinear"}, "a filter (point, bilinear or trilinear)"};
auto const mag_filter =
    word_choice_parser{{}, {"point", "bilinear"}, "a filter (point or bilinear)"};
auto const wrap_mode = word_choice_parser{{}, {"repeat", "clamp"}, "a wrap mode (repeat or clamp)"};
auto const texture_prop_def = ((attr(TK::MinFilter) >> kw("minfilter")) > min_filter) |
                              ((attr(TK::MagFilter) >> kw("magfilter")) > mag_filter) |
                              ((attr(TK::Wrap) >> kw("wrap")) > wrap_mode) |
                              ((attr(TK::WrapS) >> kw("wraps")) > wrap_mode) |
                              ((attr(TK::WrapT) >> kw("wrapt")) > wrap_mode);
auto const end_texture_def = kw("defend");
auto const deftexture_cmd_def = kw("deftexture") > name > filename > *texture_prop > end_texture;
auto const settexture_cmd_def = kw("settexture") > name;

auto const texenv_mode_def =
    word_choice_parser{{}, {"modulate", "decal", "blend"}, "a texture environment mode"};
auto const end_texenv_def = kw("defend");
auto const deftexenv_cmd_def = kw("deftexenv") > name > texenv_mode >
                               ((kw("color") > numbers(4)) | no_numbers) > end_texenv;
auto const settexenv_cmd_def = kw("settexenv") > name;

using TG = ast::TexGenKind;
auto const texgen_mode_def = ((attr(TG::Linear) >> kw("linear")) > numbers(8)) |
                             ((attr(TG::Contour) >> kw("contour")) > numbers(8)) |
                             (attr(TG::SphereMap) >> kw("spheremap") >> no_numbers) |
                             (attr(TG::Off) >> kw("off") >> no_numbers);
auto const texgen_cmd_def = kw("texgen") > texgen_mode;

auto const loadunit_cmd_def = kw("loadunit") > filename;
auto const bounds_cmd_def = kw("bounds") > number > number > number > number > number > number;
auto const origin_cmd_def = kw("origin") > number > number > number;

using LK = ast::LightKey;
auto const light_prop_def = ((attr(LK::LColor) >> kw("lcolor")) > numbers(3)) |
                            ((attr(LK::Position) >> kw("position")) > numbers(4)) |
                            ((attr(LK::SpotDirection) >> kw("spotdirection")) > numbers(3)) |
                            ((attr(LK::SpotLight) >> kw("spotlight")) > numbers(2));
auto const end_light_def = kw("defend");
auto const deflight_cmd_def = kw("deflight") > name > *light_prop > end_light;
auto const setlight_cmd_def = kw("setlight") > name;

using LMK = ast::LModelKey;
auto const lmodel_prop_def = ((attr(LMK::Ambient) >> kw("ambient")) > numbers(3)) |
                             ((attr(LMK::LocalViewer) >> kw("localviewer")) > numbers(1)) |
                             ((attr(LMK::TwoSide) >> kw("twoside")) > numbers(1)) |
                             ((attr(LMK::Attenuation) >> kw("attenuation")) > numbers(2));
auto const end_lmodel_def = kw("defend");
auto const deflmodel_cmd_def = kw("deflmodel") > name > *lmodel_prop > end_lmodel;
auto const setlmodel_cmd_def = kw("setlmodel") > name;

auto const begindecal_cmd_def = kw("begindecal") >> attr(ast::BeginDecal{});
auto const enddecal_cmd_def = kw("enddecal") >> attr(ast::EndDecal{});

// Primitives come first: they are most of every file.
auto const to_val = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };
auto const command_def =
    primitive_cmd[to_val] | setcolor_cmd[to_val] | setmaterial_cmd[to_val] |
    pushmatrix_cmd[to_val] | popmatrix_cmd[to_val] | translate_cmd[to_val] | rotate_cmd[to_val] |
    scale_cmd[to_val] | loadmatrix_cmd[to_val] | localmatrix_cmd[to_val] | settexture_cmd[to_val] |
    settexenv_cmd[to_val] | texgen_cmd[to_val] | defmaterial_cmd[to_val] | deftexture_cmd[to_val] |
    deftexenv_cmd[to_val] | loadunit_cmd[to_val] | bounds_cmd[to_val] | origin_cmd[to_val] |
    deflight_cmd[to_val] | setlight_cmd[to_val] | deflmodel_cmd[to_val] | setlmodel_cmd[to_val] |
    begindecal_cmd[to_val] | enddecal_cmd[to_val];

BOOST_SPIRIT_DEFINE(primitive_cmd, pushmatrix_cmd, popmatrix_cmd, localmatrix_cmd, translate_cmd,
                    scale_cmd, rotate_cmd, loadmatrix_cmd, setcolor_cmd, material_prop,
                    defmaterial_cmd, setmaterial_cmd, texture_prop, deftexture_cmd, settexture_cmd,
                    deftexenv_cmd, settexenv_cmd, texgen_cmd, loadunit_cmd, bounds_cmd, origin_cmd,
                    light_prop, deflight_cmd, setlight_cmd, lmodel_prop, deflmodel_cmd,
                    setlmodel_cmd, begindecal_cmd, enddecal_cmd, command, end_material, end_texture,
                    end_texenv, end_light, end_lmodel, texgen_mode, texenv_mode)

}  // namespace gdl::parser
