// Fusion adaptation of the AST, alone (boost example x3/rexpr_full).
#pragma once

#include "ast.hpp"

#include <boost/fusion/include/adapt_struct.hpp>
#include <boost/fusion/include/std_tuple.hpp>

BOOST_FUSION_ADAPT_STRUCT(gdl::ast::Translate, x, y, z)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::Scale, x, y, z)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::Origin, x, y, z)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::Bounds, x0, y0, z0, x1, y1, z1)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::LoadMatrix, m)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetColor, r, g, b, alpha)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::MaterialProp, key, values)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::DefMaterial, name, props)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetMaterial, name)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::TextureProp, key, value)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::DefTexture, name, file, props)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetTexture, name)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::DefTexEnv, name, mode, color)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetTexEnv, name)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::TexGen, kind, planes)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::LoadUnit, file)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::LightProp, key, values)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::DefLight, name, props)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetLight, name)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::LModelProp, key, values)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::DefLModel, name, props)
BOOST_FUSION_ADAPT_STRUCT(gdl::ast::SetLModel, name)
