// scenes/scene_names.cpp — the name tables. Enums of combiners/state.h take their names from
// enum_names<E>() (one spelling, GL's); the raster and scene enums are spelled here.
#include "scenes/scene_names.h"

#include <vector>

namespace ffr::names {

namespace {

template <class E>
std::vector<sj::Named<E>> from_enum_names() {
  std::vector<sj::Named<E>> t;
  const auto n = enum_names<E>();
  for (std::size_t i = 0; i < n.size(); ++i) t.push_back({n[i], static_cast<E>(i)});
  return t;
}

}  // namespace

#define FFR_COMBINER_TABLE(E)                              \
  template <>                                              \
  std::span<const sj::Named<E>> table<E>() {               \
    static const std::vector<sj::Named<E>> t = from_enum_names<E>(); \
    return t;                                              \
  }

FFR_COMBINER_TABLE(BaseFormat)
FFR_COMBINER_TABLE(TexEnvMode)
FFR_COMBINER_TABLE(CombineFunc)
FFR_COMBINER_TABLE(Source)
FFR_COMBINER_TABLE(Operand)
FFR_COMBINER_TABLE(CompareFunc)
FFR_COMBINER_TABLE(BlendFactor)
#undef FFR_COMBINER_TABLE

// GL spells the equations FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX;
// combiners/state.h drops FUNC_. Both spellings are accepted.
template <>
std::span<const sj::Named<BlendEquation>> table<BlendEquation>() {
  static const std::vector<sj::Named<BlendEquation>> t = [] {
    auto v = from_enum_names<BlendEquation>();
    v.push_back({"func_add", BlendEquation::FuncAdd});
    v.push_back({"func_subtract", BlendEquation::FuncSubtract});
    v.push_back({"func_reverse_subtract", BlendEquation::FuncReverseSubtract});
    return v;
  }();
  return t;
}

template <>
std::span<const sj::Named<Filter>> table<Filter>() {
  static const sj::Named<Filter> t[] = {
      {"nearest", Filter::Nearest},
      {"linear", Filter::Linear},
      {"nearest_mipmap_nearest", Filter::NearestMipmapNearest},
      {"linear_mipmap_nearest", Filter::LinearMipmapNearest},
      {"nearest_mipmap_linear", Filter::NearestMipmapLinear},
      {"linear_mipmap_linear", Filter::LinearMipmapLinear},
  };
  return t;
}

template <>
std::span<const sj::Named<Wrap>> table<Wrap>() {
  static const sj::Named<Wrap> t[] = {
      {"repeat", Wrap::Repeat},
      {"clamp", Wrap::Clamp},
      {"clamp_to_edge", Wrap::ClampToEdge},
      {"clamp_to_border", Wrap::ClampToBorder},
      {"mirrored_repeat", Wrap::MirroredRepeat},
  };
  return t;
}

template <>
std::span<const sj::Named<ShadeModel>> table<ShadeModel>() {
  static const sj::Named<ShadeModel> t[] = {{"smooth", ShadeModel::Smooth}, {"flat", ShadeModel::Flat}};
  return t;
}

template <>
std::span<const sj::Named<Primitive>> table<Primitive>() {
  static const sj::Named<Primitive> t[] = {
      {"triangles", Primitive::Triangles}, {"points", Primitive::Points}, {"lines", Primitive::Lines}, {"line_strip", Primitive::LineStrip}};
  return t;
}

template <>
std::span<const sj::Named<StencilOp>> table<StencilOp>() {
  static const sj::Named<StencilOp> t[] = {{"keep", StencilOp::Keep},         {"zero", StencilOp::Zero},         {"replace", StencilOp::Replace},
                                           {"incr", StencilOp::Incr},         {"decr", StencilOp::Decr},         {"invert", StencilOp::Invert},
                                           {"incr_wrap", StencilOp::IncrWrap}, {"decr_wrap", StencilOp::DecrWrap}};
  return t;
}

template <>
std::span<const sj::Named<LogicOp>> table<LogicOp>() {
  static const sj::Named<LogicOp> t[] = {
      {"clear", LogicOp::Clear},   {"and", LogicOp::And},       {"and_reverse", LogicOp::AndReverse},     {"copy", LogicOp::Copy},
      {"and_inverted", LogicOp::AndInverted}, {"noop", LogicOp::Noop}, {"xor", LogicOp::Xor},           {"or", LogicOp::Or},
      {"nor", LogicOp::Nor},       {"equiv", LogicOp::Equiv},   {"invert", LogicOp::Invert},             {"or_reverse", LogicOp::OrReverse},
      {"copy_inverted", LogicOp::CopyInverted}, {"or_inverted", LogicOp::OrInverted}, {"nand", LogicOp::Nand}, {"set", LogicOp::Set}};
  return t;
}

template <>
std::span<const sj::Named<CullFace>> table<CullFace>() {
  static const sj::Named<CullFace> t[] = {
      {"back", CullFace::Back}, {"front", CullFace::Front}, {"front_and_back", CullFace::FrontAndBack}};
  return t;
}

template <>
std::span<const sj::Named<FrontFace>> table<FrontFace>() {
  static const sj::Named<FrontFace> t[] = {{"ccw", FrontFace::Ccw}, {"cw", FrontFace::Cw}};
  return t;
}

template <>
std::span<const sj::Named<TexGenMode>> table<TexGenMode>() {
  static const sj::Named<TexGenMode> t[] = {{"object_linear", TexGenMode::ObjectLinear},
                                            {"eye_linear", TexGenMode::EyeLinear},
                                            {"sphere_map", TexGenMode::SphereMap},
                                            {"reflection_map", TexGenMode::ReflectionMap},
                                            {"normal_map", TexGenMode::NormalMap}};
  return t;
}

template <>
std::span<const sj::Named<MaterialFace>> table<MaterialFace>() {
  static const sj::Named<MaterialFace> t[] = {
      {"front_and_back", MaterialFace::FrontAndBack}, {"front", MaterialFace::Front}, {"back", MaterialFace::Back}};
  return t;
}

template <>
std::span<const sj::Named<ColorMaterialMode>> table<ColorMaterialMode>() {
  static const sj::Named<ColorMaterialMode> t[] = {{"ambient_and_diffuse", ColorMaterialMode::AmbientAndDiffuse},
                                                   {"emission", ColorMaterialMode::Emission},
                                                   {"ambient", ColorMaterialMode::Ambient},
                                                   {"diffuse", ColorMaterialMode::Diffuse},
                                                   {"specular", ColorMaterialMode::Specular}};
  return t;
}

template <>
std::span<const sj::Named<FogMode>> table<FogMode>() {
  static const sj::Named<FogMode> t[] = {{"linear", FogMode::Linear}, {"exp", FogMode::Exp}, {"exp2", FogMode::Exp2}};
  return t;
}

// FOG_COORD_SRC: FRAGMENT_DEPTH or FOG_COORD (GL 1.5; GL 1.4 spelled it FOG_COORDINATE).
template <>
std::span<const sj::Named<FogSource>> table<FogSource>() {
  static const sj::Named<FogSource> t[] = {
      {"fragment_depth", FogSource::FragmentDepth}, {"fog_coord", FogSource::FogCoord}, {"fog_coordinate", FogSource::FogCoord}};
  return t;
}

template <>
std::span<const sj::Named<Technique>> table<Technique>() {
  static const sj::Named<Technique> t[] = {
      {"gouraud", Technique::Gouraud},
      {"textured", Technique::Textured},
      {"emboss", Technique::Emboss},
      {"emboss_combine", Technique::EmbossCombine},
      {"dot3", Technique::Dot3},
      {"dot3_cubemap", Technique::Dot3Cubemap},
      {"tangent_frames", Technique::TangentFrames},
  };
  return t;
}

template <>
std::span<const sj::Named<EmbossStage>> table<EmbossStage>() {
  static const sj::Named<EmbossStage> t[] = {
      {"halved", EmbossStage::Halved}, {"inverted", EmbossStage::Inverted}, {"sum", EmbossStage::Sum}, {"full", EmbossStage::Full}};
  return t;
}

template <>
std::span<const sj::Named<TangentMethod>> table<TangentMethod>() {
  static const sj::Named<TangentMethod> t[] = {{"lengyel", TangentMethod::Lengyel}, {"article", TangentMethod::Article}};
  return t;
}

template <>
std::span<const sj::Named<HeightGradient>> table<HeightGradient>() {
  static const sj::Named<HeightGradient> t[] = {
      {"central_difference", HeightGradient::CentralDifference}, {"sobel", HeightGradient::Sobel}};
  return t;
}

template <>
std::span<const sj::Named<HeightEdges>> table<HeightEdges>() {
  static const sj::Named<HeightEdges> t[] = {{"wrap", HeightEdges::Wrap}, {"clamp", HeightEdges::Clamp}};
  return t;
}

template <>
std::span<const sj::Named<CubeMapRounding>> table<CubeMapRounding>() {
  static const sj::Named<CubeMapRounding> t[] = {{"truncate", CubeMapRounding::Truncate}, {"nearest", CubeMapRounding::Nearest}};
  return t;
}

}  // namespace ffr::names
