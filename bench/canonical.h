// bench/canonical.h — the canonical fill-rate states (bench/README.md), shared by
// bench/fillrate.cpp (ffraster and llvmpipe side by side) and the tests that check the
// benchmarked output against the reference path.
// One screen-filling quad (two triangles) at the clip-space corners with identity matrices, no
// depth test, corner colours red, green, blue, white, smooth shading, texture coordinates
// (0,0), (4,0), (4,4), (0,4) on every enabled unit, 256×256 RGBA8 textures of seeded random
// bytes, REPEAT, LINEAR min and mag (NEAREST for dot3_nearest), no mipmaps.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "raster/draw.h"

namespace ffr::bench {

inline constexpr int kWidth = 1920;
inline constexpr int kHeight = 1080;

inline const std::array<const char*, 5> kStates = {"gouraud", "modulate", "dot3", "dot3_nearest", "emboss_pass"};

inline Texture random_texture(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  TexImage img;
  img.width = img.height = 256;
  img.texels.resize(256 * 256);
  for (auto& t : img.texels) {
    const std::uint64_t v = rng();
    t = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
  }
  return Texture::make_2d(BaseFormat::Rgba, {img});
}

struct Canonical {
  VertexArrays vertices;
  std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  Texture tex0 = random_texture(1);
  Texture tex1 = random_texture(2);
  DrawState state;

  explicit Canonical(const std::string& name) {
    vertices.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
    vertices.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
    const std::vector<glm::vec4> tc = {{0, 0, 0, 1}, {4, 0, 0, 1}, {4, 4, 0, 1}, {0, 4, 0, 1}};
    SamplerState linear;
    linear.min_filter = Filter::Linear;
    linear.mag_filter = Filter::Linear;
    auto enable = [&](int u, const Texture& t) {
      vertices.texcoords[u] = tc;
      state.textures[u] = &t;
      state.samplers[u] = linear;
      state.fragment.units[u].enabled = true;
      state.fragment.units[u].format = BaseFormat::Rgba;
    };
    if (name == "modulate" || name == "emboss_pass") {
      enable(0, tex0);
      state.fragment.units[0].env.mode = TexEnvMode::Modulate;
      if (name == "emboss_pass") {
        state.fragment.blend.enabled = true;
        state.fragment.blend.src_rgb = state.fragment.blend.src_alpha = BlendFactor::One;
        state.fragment.blend.dst_rgb = state.fragment.blend.dst_alpha = BlendFactor::One;
      }
    } else if (name == "dot3" || name == "dot3_nearest") {
      enable(0, tex0);
      enable(1, tex1);
      TexEnv& e0 = state.fragment.units[0].env;
      e0.mode = TexEnvMode::Combine;
      e0.combine_rgb = CombineFunc::Dot3Rgb;
      e0.source_rgb[0] = Source::Texture;
      e0.source_rgb[1] = Source::PrimaryColor;
      state.fragment.units[1].env.mode = TexEnvMode::Modulate;
      if (name == "dot3_nearest") {
        for (int u = 0; u < 2; ++u) state.samplers[u].min_filter = state.samplers[u].mag_filter = Filter::Nearest;
      }
    }
  }
};

}  // namespace ffr::bench
