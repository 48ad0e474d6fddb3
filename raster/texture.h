// raster/texture.h — texture images, sampler state and texel lookup (GL 1.5 §3.8).
// In: a texture object (1D, 2D, 3D or cube map, one of the six base formats, 8 bits per
// component, optional mipmap chain), its sampler state, and per fragment the coordinates (s, t, r) after
// division by q plus their screen-space derivatives. Out: one filtered texel, rounded to 8 bits
// once, with components at their GL places (L and I in r, A in a; combiners/texenv.h expands it).
// The fixed-point formats used by filtering are written down in raster/README.md, section
// "Texture sampling"; raster/texture_ref.h is the slow reference the tests hold sample() to.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "combiners/state.h"
#include "combiners/unorm8.h"

namespace ffr {

// A 1D texture (GL_TEXTURE_1D) is a 2D one of height 1 sampled at t = 1/2 with no t
// derivatives: then GL's 1D filtering and λ (of s alone) are the 2D ones exactly.
// A 3D texture (GL_TEXTURE_3D) has levels of width × height × depth texels, filtered in s, t and
// r (trilinear within a level for LINEAR, §3.8.8).
enum class TextureTarget : std::uint8_t { Texture2D, CubeMap, Texture1D, Texture3D };
enum class Wrap : std::uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class Filter : std::uint8_t {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear,
};
// DEPTH_TEXTURE_MODE (§3.8.13 table 3.23): the base format a depth texel D_t (or the result of
// its comparison) is returned as: (D_t, D_t, D_t, 1), (D_t, D_t, D_t, D_t) or (0, 0, 0, D_t).
enum class DepthMode : std::uint8_t { Luminance, Intensity, Alpha };
// Cube faces in GL's order TEXTURE_CUBE_MAP_POSITIVE_X .. NEGATIVE_Z.
enum class CubeFace : std::uint8_t { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

// The largest width or height of a level (llvmpipe's MAX_TEXTURE_SIZE). It bounds the
// fixed-point texel coordinates: 256 · 16384 · 2 = 2^23 fits an int32 with room to spare, and
// a float coordinate times 256 · 16384 is exact in a double (24 + 22 bits < 53).
inline constexpr int kMaxTextureSize = 16384;
// The largest width, height or depth of a 3D level (llvmpipe's MAX_3D_TEXTURE_SIZE, 2^(12 − 1)
// from its 12 3D levels), and the most texels one 3D level may hold: 2048³ is 2^33 texels
// (32 GiB), so the sizes alone do not bound memory; 2^28 texels is 1 GiB of RGBA8 (llvmpipe
// refuses resources above 2 GiB).
inline constexpr int kMax3DTextureSize = 2048;
inline constexpr std::size_t kMax3DTexels = std::size_t{1} << 28;
// MAX_TEXTURE_LOD_BIAS (llvmpipe reports 16): the bias sum is clamped to ±16 (§3.8.8).
inline constexpr float kMaxTextureLodBias = 16.0f;

// One mipmap level (or cube face level): width × height × depth texels, row 0 at t = 0 (the
// bottom of the texture, GL order), slice 0 at r = 0, each texel RGBA with components at their GL
// places. depth is 1 except in a 3D texture; it comes last so that {w, h, texels} is a 2D image.
// A depth texture's level holds depth_texels instead of texels: 32-bit unsigned normalized values
// k / (2^32 − 1), the depth buffer's format, so that a copy of the depth buffer keeps every bit.
struct TexImage {
  int width = 0;
  int height = 0;
  std::vector<Rgba8> texels;  // width * height * depth, row-major from row 0, slice after slice
  int depth = 1;
  // Border width 1 (GL 1.5 §3.8.1): 0 for a level without a border, else the number of axes that
  // have one (1 for a 1D level, 2 for a 2D or cube face level, 3 for a 3D level). `bordered`
  // then holds the level with its border, (width + 2) texels per row, height + 2 rows when
  // border_axes >= 2 (else one), depth + 2 slices when border_axes == 3 (else one), index −1
  // first. Its interior equals `texels`; lookups read it only for an index just outside the level.
  int border_axes = 0;
  std::vector<Rgba8> bordered{};
  std::vector<std::uint32_t> depth_texels{};  // width * height in a depth texture, else empty
  std::vector<std::uint32_t> bordered_depth{};  // a depth level with a border: as `bordered`
  Rgba8 at(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
  std::uint32_t depth_at(int x, int y) const { return depth_texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  Rgba8 at(int x, int y, int z) const {
    return texels[(static_cast<std::size_t>(z) * static_cast<std::size_t>(height) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
  // The texel at an index outside the level (§3.8.8): the border texel when the level has a
  // border and every index is within [−1, size] on the axes that have one, else
  // TEXTURE_BORDER_COLOR. Axes without a border ignore their index (a 1D level's t, a 2D level's r).
  Rgba8 outside(int i, int j, int k, Rgba8 border_color) const;
  // The level with its border as GL stores it, (w + 2b) × (h + 2b) × (d + 2b) texels for the
  // axes that have one (b = 1), row-major from index −b; `texels` for a level without a border.
  std::vector<Rgba8> with_border() const;
  // Writes texel (i, j, k), −1 <= i <= width etc. on the border axes, 0 <= i < width elsewhere, into
  // `texels` and `bordered`. The index must be valid.
  void set(int i, int j, int k, Rgba8 v);
  // A level of interior size w × h × d with a border on `axes` axes, from the image GL stores
  // (with_border()'s layout). std::invalid_argument if the sizes do not match.
  static TexImage from_bordered(int w, int h, int d, int axes, std::vector<Rgba8> image);
  // The same for a depth level (1D or 2D: axes 1 or 2) and its 32-bit depth values.
  static TexImage from_bordered_depth(int w, int h, int axes, std::vector<std::uint32_t> image);
  std::uint32_t outside_depth(int i, int j, std::uint32_t border_depth) const;
  std::vector<std::uint32_t> depth_with_border() const;
  void set_depth(int i, int j, std::uint32_t v);
  friend bool operator==(const TexImage&, const TexImage&) = default;
};

// Texture object parameters (GL 1.5 table 6.16 defaults, §3.8.4 TEXTURE_LOD_BIAS).
struct SamplerState {
  Filter min_filter = Filter::NearestMipmapLinear;
  Filter mag_filter = Filter::Linear;
  Wrap wrap_s = Wrap::Repeat;
  Wrap wrap_t = Wrap::Repeat;
  Wrap wrap_r = Wrap::Repeat;  // 3D textures only: 1D, 2D and cube lookups wrap s and t alone (§3.8.6)
  Rgba8 border_color{};  // TEXTURE_BORDER_COLOR converted to 8 bits, components at GL places
  float min_lod = -1000.0f;
  float max_lod = 1000.0f;
  int base_level = 0;
  int max_level = 1000;
  float lod_bias = 0.0f;  // texture object bias plus texture unit bias (TEXTURE_FILTER_CONTROL)
  // Depth textures only (§3.8.4, §3.8.13-§3.8.14): DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_MODE
  // (compare = COMPARE_R_TO_TEXTURE), TEXTURE_COMPARE_FUNC, and the border's depth (the first
  // component of TEXTURE_BORDER_COLOR in depth units).
  DepthMode depth_mode = DepthMode::Luminance;
  bool compare = false;
  CompareFunc compare_func = CompareFunc::Lequal;
  std::uint32_t border_depth = 0;
  friend bool operator==(const SamplerState&, const SamplerState&) = default;
};

// A texture object: its target, base internal format, and levels (levels[face][level]; a 2D
// texture has one face). Validated on construction.
class Texture {
 public:
  Texture() = default;
  // Throws std::invalid_argument on an empty level list, sizes that are not positive or exceed
  // kMaxTextureSize, a depth other than 1, texel counts that do not match, or (cube) a level
  // that is not square.
  // A mipmap chain whose sizes do not follow level 0 is accepted: it makes the texture
  // incomplete for mipmapping filters (§3.8.10), as in GL.
  static Texture make_2d(BaseFormat format, std::vector<TexImage> levels);
  // Levels of height 1 (std::invalid_argument otherwise).
  static Texture make_1d(BaseFormat format, std::vector<TexImage> levels);
  static Texture make_cube(BaseFormat format, std::array<std::vector<TexImage>, 6> faces);
  // Levels of any depth; std::invalid_argument on a side outside 1..kMax3DTextureSize, more
  // than kMax3DTexels texels in a level, or a texel count other than width·height·depth.
  static Texture make_3d(BaseFormat format, std::vector<TexImage> levels);
  // Depth textures (GL 1.5: 1D and 2D only): levels whose depth_texels hold width·height values
  // and whose texels are empty (std::invalid_argument otherwise, and as make_2d / make_1d).
  static Texture make_depth_2d(std::vector<TexImage> levels);
  static Texture make_depth_1d(std::vector<TexImage> levels);
  // Replaces levels 1..p of every face by the chain built from level 0 (p = ⌊log2 max(w, h)⌋,
  // sizes max(1, ⌊size/2⌋) per step), as GENERATE_MIPMAP / gluBuild2DMipmaps would: each texel
  // of level i+1 is the mean of a 2×2 block of level i (a 2×1 or 1×2 block where a size is 1;
  // the last row or column of an odd size is not read), rounded once per level, ties to even.
  // A 3D texture halves its depth too (p = ⌊log2 max(w, h, d)⌋) and takes the mean of a 2×2×2
  // block, a size-1 dimension reading its single texel twice, again rounded once per level.
  // A depth texture's level i+1 is the mean of the same 2×2 block of 32-bit depth values,
  // round((a + b + c + d) / 4) ties to even, computed exactly in 64 bits.
  void generate_mipmaps();

  TextureTarget target() const { return target_; }
  // A depth texture's format() is Luminance; sampled_format() says what a sampler returns.
  BaseFormat format() const { return format_; }
  bool is_depth() const { return depth_; }
  int face_count() const { return target_ == TextureTarget::CubeMap ? 6 : 1; }
  int level_count(int face = 0) const { return static_cast<int>(faces_[face].size()); }
  const TexImage& level(int lvl, int face = 0) const { return faces_[face][lvl]; }
  // GL 1.5 §3.8.10: with this sampler, is the texture complete? A unit whose texture is not
  // complete behaves as if disabled. Mipmapping filters need levels base..q (q = min(p,
  // max_level), base <= max_level) with sizes halving from the base (a 3D texture's depth too,
  // q from max(w, h, d)); cube maps need six square faces of equal size (cube complete), and per
  // face the same for mipmapping filters.
  bool complete(const SamplerState& s) const;

  // A 2D texture whose levels all have power-of-two sides (at most kMaxPackedLevels of them)
  // also keeps a copy of every level in one buffer, level i from packed_offset(i): the span
  // kernels address any level of the chain with 32-bit indices (raster/span_kernels.h). Each
  // copy is (w + 1) × (h + 1) texels, rows of w + 1, the first column and row repeated after the
  // last: REPEAT's wrap, so that a bilinear footprint is two 8-byte loads.
  static constexpr int kMaxPackedLevels = 16;
  const Rgba8* packed() const { return packed_.empty() ? nullptr : packed_.data(); }
  std::uint32_t packed_offset(int lvl) const { return packed_offset_[static_cast<std::size_t>(lvl)]; }

 private:
  TextureTarget target_ = TextureTarget::Texture2D;
  BaseFormat format_ = BaseFormat::Rgba;
  bool depth_ = false;
  std::array<std::vector<TexImage>, 6> faces_{};
  std::vector<Rgba8> packed_;
  std::array<std::uint32_t, kMaxPackedLevels> packed_offset_{};
  void pack();
};

// The base format of what sample() returns for tex under s: the texture's, or for a depth
// texture the one DEPTH_TEXTURE_MODE names (texenv treats the texel as that format).
BaseFormat sampled_format(const Texture& tex, const SamplerState& s);

// What the trilinear span kernel needs to know of a (texture, sampler) pair it can take: a 2D
// texture with packed levels, REPEAT on s and t, MIN = LINEAR_MIPMAP_LINEAR, MAG = LINEAR,
// levels base..q present. The λ parameters are quantised as sample() quantises them.
struct RepeatPotChain {
  const Rgba8* texels = nullptr;  // Texture::packed()
  std::array<std::uint32_t, Texture::kMaxPackedLevels> offset{};
  std::array<std::int32_t, Texture::kMaxPackedLevels> w_log2{}, h_log2{};
  int base = 0, q = 0;
  int base_w = 0, base_h = 0;
  std::int32_t bias_fx = 0, min_fx = 0, max_fx = 0;
};
// Whether `tex` with `s` is such a pair; fills `out` when it is. `tex` must be complete for `s`.
bool repeat_pot_chain(const Texture& tex, const SamplerState& s, RepeatPotChain& out);
// Whether two chains differ in their texels only (level layout, sizes, base and top level, LOD
// parameters): then one λ, level choice and weights serve both.
bool same_layout(const RepeatPotChain& a, const RepeatPotChain& b);

// Per fragment texture coordinate input: (s, t, r) already divided by q; for a cube map the
// direction (s, t, r) = (rx, ry, rz). Derivatives are with respect to window x and y, used for λ
// (§3.8.8). For a 2D texture they are of s and t (r and its derivatives are ignored); for a 3D
// texture of s, t and r. For a cube map they are of the direction (drdx, drdy give r's); sample() turns them into derivatives
// of the face coordinates by the quotient rule. All zero means magnification.
struct TexCoord {
  float s = 0, t = 0, r = 0;
  float dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
  float drdx = 0, drdy = 0;
};

// One filtered texel for a fragment (§3.8.6-§3.8.9): cube face selection, λ with bias and
// clamps, the c = 0.5 magnification switch-over, wrap modes, border colour, NEAREST/LINEAR and
// the mipmap filters. The texture must be complete for the sampler; when a needed level is
// missing anyway the result is (0,0,0,0). A depth texture filters its depth values, or with
// compare the 0/1 results of comparing r with each texel (§3.8.14, percentage closer), rounds
// once to 8 bits and places the value as DEPTH_TEXTURE_MODE says (raster/README.md).
Rgba8 sample(const Texture& tex, const SamplerState& s, const TexCoord& tc);

// sample() for n fragments: out[i] = sample(tex, s, tc[i]), with the per-texture and
// per-sampler set-up done once.
void sample_span(const Texture& tex, const SamplerState& s, const TexCoord* tc, std::size_t n, Rgba8* out);

}  // namespace ffr
