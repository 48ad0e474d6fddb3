// scenes/scene_names.h — the name tables of the scene format: every GL enum the pipeline
// supports by its lower-case GL name (no GL_ prefix), with the aliases scene files may use
// ("func_add" for "add", "src0_rgb" spellings are keys and live in scene_passes.cpp).
// In: nothing. Out: tables of (name, value) for scene_json.h's Node::name().
#pragma once

#include <span>
#include <string_view>

#include "combiners/state.h"
#include "raster/draw.h"
#include "raster/texture.h"
#include "scenes/normalmap.h"
#include "scenes/scene.h"
#include "scenes/scene_json.h"
#include "scenes/tangent.h"
#include "scenes/texgen.h"

namespace ffr::names {

template <class E>
std::span<const sj::Named<E>> table();

// Declared here so that every user sees the specialisations (defined in scene_names.cpp).
template <>
std::span<const sj::Named<BaseFormat>> table<BaseFormat>();
template <>
std::span<const sj::Named<TexEnvMode>> table<TexEnvMode>();
template <>
std::span<const sj::Named<CombineFunc>> table<CombineFunc>();
template <>
std::span<const sj::Named<Source>> table<Source>();
template <>
std::span<const sj::Named<Operand>> table<Operand>();
template <>
std::span<const sj::Named<CompareFunc>> table<CompareFunc>();
template <>
std::span<const sj::Named<BlendFactor>> table<BlendFactor>();
template <>
std::span<const sj::Named<BlendEquation>> table<BlendEquation>();
template <>
std::span<const sj::Named<Filter>> table<Filter>();
template <>
std::span<const sj::Named<Wrap>> table<Wrap>();
template <>
std::span<const sj::Named<ShadeModel>> table<ShadeModel>();
template <>
std::span<const sj::Named<Primitive>> table<Primitive>();
template <>
std::span<const sj::Named<StencilOp>> table<StencilOp>();
template <>
std::span<const sj::Named<LogicOp>> table<LogicOp>();
template <>
std::span<const sj::Named<CullFace>> table<CullFace>();
template <>
std::span<const sj::Named<FrontFace>> table<FrontFace>();
template <>
std::span<const sj::Named<FogMode>> table<FogMode>();
template <>
std::span<const sj::Named<FogSource>> table<FogSource>();
template <>
std::span<const sj::Named<MaterialFace>> table<MaterialFace>();
template <>
std::span<const sj::Named<TexGenMode>> table<TexGenMode>();
template <>
std::span<const sj::Named<ColorMaterialMode>> table<ColorMaterialMode>();
template <>
std::span<const sj::Named<Technique>> table<Technique>();
template <>
std::span<const sj::Named<EmbossStage>> table<EmbossStage>();
template <>
std::span<const sj::Named<TangentMethod>> table<TangentMethod>();
template <>
std::span<const sj::Named<HeightGradient>> table<HeightGradient>();
template <>
std::span<const sj::Named<HeightEdges>> table<HeightEdges>();
template <>
std::span<const sj::Named<CubeMapRounding>> table<CubeMapRounding>();

// The first name of a value in its table (the canonical spelling).
template <class E>
std::string_view of(E v) {
  for (const auto& n : table<E>())
    if (n.value == v) return n.name;
  return "?";
}

}  // namespace ffr::names
