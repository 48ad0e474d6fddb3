// raster/texture.cpp — texture objects (validation, GENERATE_MIPMAP, completeness §3.8.10) and
// the fast texel lookup (GL 1.5 §3.8.6 cube maps, §3.8.7 wrap modes, §3.8.8 minification and λ,
// §3.8.9 magnification; 3D textures filtered in s, t and r). In: a Texture, a SamplerState and
// per-fragment TexCoords. Out: one 8-bit RGBA texel per fragment, rounded once. The fixed-point
// formats are in texture_fixed.h and raster/README.md; texture_ref.cpp is the per-texel
// reference this file must equal.
#include "raster/texture.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "raster/texture_fixed.h"

namespace ffr {

// ---------------------------------------------------------------------------------------------
// Texture objects
// ---------------------------------------------------------------------------------------------

namespace {

bool is_mipmap(Filter f) { return f >= Filter::NearestMipmapNearest; }

int floor_log2(int x) { return std::bit_width(static_cast<unsigned>(x)) - 1; }

// The sizes of a level's image with its border (TexImage::bordered).
struct BorderedSize {
  int w, h, d;
};
BorderedSize bordered_size(const TexImage& img) {
  return {img.width + 2, img.border_axes >= 2 ? img.height + 2 : 1, img.border_axes == 3 ? img.depth + 2 : 1};
}
std::size_t bordered_count(const TexImage& img) {
  const BorderedSize b = bordered_size(img);
  return static_cast<std::size_t>(b.w) * static_cast<std::size_t>(b.h) * static_cast<std::size_t>(b.d);
}
// Where (i, j, k) is in `bordered`; an axis without a border has one index there.
std::size_t bordered_index(const TexImage& img, int i, int j, int k) {
  const BorderedSize b = bordered_size(img);
  const int y = img.border_axes >= 2 ? j + 1 : 0, z = img.border_axes == 3 ? k + 1 : 0;
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(b.h) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(b.w) +
         static_cast<std::size_t>(i + 1);
}

// A level's border: none, or on exactly the axes its target has, with an image of that size.
void check_border(const TexImage& img, int axes, const char* what, bool depth_texture = false) {
  if (img.border_axes == 0) {
    if (!img.bordered.empty() || !img.bordered_depth.empty())
      throw std::invalid_argument(std::string(what) + ": border texels on a level without a border");
    return;
  }
  if (img.border_axes != axes) throw std::invalid_argument(std::string(what) + ": a border on the wrong number of axes");
  if ((depth_texture ? img.bordered_depth.size() : img.bordered.size()) != bordered_count(img) ||
      (depth_texture ? !img.bordered.empty() : !img.bordered_depth.empty()))
    throw std::invalid_argument(std::string(what) + ": border image size does not match");
}

void check_image(const TexImage& img, bool square, int border_axes, const char* what, bool depth_texture = false) {
  if (img.width <= 0 || img.height <= 0 || img.width > kMaxTextureSize || img.height > kMaxTextureSize)
    throw std::invalid_argument(std::string(what) + ": level size must be in 1.." + std::to_string(kMaxTextureSize));
  if (img.depth != 1) throw std::invalid_argument(std::string(what) + ": a level of depth other than 1");
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  if ((depth_texture ? img.depth_texels.size() : img.texels.size()) != n || (depth_texture ? !img.texels.empty() : !img.depth_texels.empty()))
    throw std::invalid_argument(std::string(what) + ": texel count does not match width * height");
  if (square && img.width != img.height) throw std::invalid_argument(std::string(what) + ": cube map levels must be square");
  check_border(img, border_axes, what, depth_texture);
}

// Sides of at most 2048 make w·h·d at most 2^33: no size_t overflow, but more memory than any
// level should take, hence kMax3DTexels.
void check_image_3d(const TexImage& img) {
  const auto side_ok = [](int n) { return n >= 1 && n <= kMax3DTextureSize; };
  if (!side_ok(img.width) || !side_ok(img.height) || !side_ok(img.depth))
    throw std::invalid_argument("make_3d: level size must be in 1.." + std::to_string(kMax3DTextureSize));
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * static_cast<std::size_t>(img.depth);
  if (n > kMax3DTexels) throw std::invalid_argument("make_3d: a level of more than 2^28 texels");
  if (img.texels.size() != n || !img.depth_texels.empty()) throw std::invalid_argument("make_3d: texel count does not match width * height * depth");
  check_border(img, 3, "make_3d");
}

// round(sum / 4), ties to even: the mean of four 8-bit values.
std::uint8_t mean4(int a, int b, int c, int d) {
  return static_cast<std::uint8_t>(tex::rne_shift(static_cast<std::uint32_t>(a + b + c + d), 2));
}

// The 2×2×2 mean of a 3D level: per channel rne(sum / 8) of the eight texels at (2x + {0, dx},
// 2y + {0, dy}, 2z + {0, dz}), a size-1 dimension (d· = 0) reading its texel twice.
TexImage halve_3d(const TexImage& src) {
  TexImage dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.depth = std::max(1, src.depth / 2);
  dst.texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height) * static_cast<std::size_t>(dst.depth));
  const int dx = src.width > 1 ? 1 : 0, dy = src.height > 1 ? 1 : 0, dz = src.depth > 1 ? 1 : 0;
  std::size_t o = 0;
  for (int z = 0; z < dst.depth; ++z)
    for (int y = 0; y < dst.height; ++y)
      for (int x = 0; x < dst.width; ++x) {
        const int x0 = dx ? 2 * x : 0, y0 = dy ? 2 * y : 0, z0 = dz ? 2 * z : 0;
        std::uint32_t sum[4] = {0, 0, 0, 0};
        for (int k = 0; k < 8; ++k) {
          const Rgba8 p = src.at(x0 + (k & 1) * dx, y0 + ((k >> 1) & 1) * dy, z0 + (k >> 2) * dz);
          sum[0] += p.r, sum[1] += p.g, sum[2] += p.b, sum[3] += p.a;
        }
        dst.texels[o++] = {static_cast<std::uint8_t>(tex::rne_shift(sum[0], 3)), static_cast<std::uint8_t>(tex::rne_shift(sum[1], 3)),
                           static_cast<std::uint8_t>(tex::rne_shift(sum[2], 3)), static_cast<std::uint8_t>(tex::rne_shift(sum[3], 3))};
      }
  return dst;
}

// The two source indices of destination index x along one axis of a bordered level's halving
// (dst size dst_n, src size src_n): the border index itself twice on a bordered axis, (2x, 2x + 1)
// inside, x's single source twice where the source size is 1.
void block_sources(int x, int dst_n, int src_n, bool border, int (&out)[2]) {
  if (border && (x < 0 || x >= dst_n)) out[0] = out[1] = x < 0 ? -1 : src_n;
  else if (src_n > 1) out[0] = 2 * x, out[1] = 2 * x + 1;
  else out[0] = out[1] = 0;
}

// The next level of a level with a border: every texel of the result, border included, is
// rne(sum / 8) of the 2×2×2 block whose source indices are, per axis, (2x, 2x + 1) inside (x, x
// twice where the source size is 1), and the border index itself twice on the border (−1 from −1,
// size from size); an axis without a border contributes its single index twice. Inside, that is
// halve()'s and halve_3d()'s mean exactly; along the border it is the border's own 1D or 2D mean,
// and a corner is kept.
TexImage halve_bordered(const TexImage& src) {
  TexImage dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = src.border_axes >= 2 ? std::max(1, src.height / 2) : src.height;
  dst.depth = src.border_axes == 3 ? std::max(1, src.depth / 2) : src.depth;
  dst.border_axes = src.border_axes;
  dst.bordered.resize(bordered_count(dst));
  const int b2 = src.border_axes >= 2 ? 1 : 0, b3 = src.border_axes == 3 ? 1 : 0;
  for (int z = -b3; z < dst.depth + b3; ++z)
    for (int y = -b2; y < dst.height + b2; ++y)
      for (int x = -1; x <= dst.width; ++x) {
        int ix[2], iy[2], iz[2];
        block_sources(x, dst.width, src.width, true, ix);
        block_sources(y, dst.height, src.height, b2 != 0, iy);
        block_sources(z, dst.depth, src.depth, b3 != 0, iz);
        std::uint32_t sum[4] = {0, 0, 0, 0};
        for (int k = 0; k < 8; ++k) {
          const Rgba8 p = src.bordered[bordered_index(src, ix[k & 1], iy[(k >> 1) & 1], iz[k >> 2])];
          sum[0] += p.r, sum[1] += p.g, sum[2] += p.b, sum[3] += p.a;
        }
        dst.bordered[bordered_index(dst, x, y, z)] = {
            static_cast<std::uint8_t>(tex::rne_shift(sum[0], 3)), static_cast<std::uint8_t>(tex::rne_shift(sum[1], 3)),
            static_cast<std::uint8_t>(tex::rne_shift(sum[2], 3)), static_cast<std::uint8_t>(tex::rne_shift(sum[3], 3))};
      }
  dst.texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height) * static_cast<std::size_t>(dst.depth));
  std::size_t o = 0;
  for (int z = 0; z < dst.depth; ++z)
    for (int y = 0; y < dst.height; ++y)
      for (int x = 0; x < dst.width; ++x) dst.texels[o++] = dst.bordered[bordered_index(dst, x, y, z)];
  return dst;
}

// halve_bordered() for a depth level with a border: the same blocks, rne(sum / 8) of 32-bit
// values in 64 bits (inside, halve_depth()'s mean exactly).
TexImage halve_depth_bordered(const TexImage& src) {
  TexImage dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = src.border_axes >= 2 ? std::max(1, src.height / 2) : src.height;
  dst.border_axes = src.border_axes;
  dst.bordered_depth.resize(bordered_count(dst));
  const int b2 = src.border_axes >= 2 ? 1 : 0;
  for (int y = -b2; y < dst.height + b2; ++y)
    for (int x = -1; x <= dst.width; ++x) {
      int ix[2], iy[2];
      block_sources(x, dst.width, src.width, true, ix);
      block_sources(y, dst.height, src.height, b2 != 0, iy);
      std::uint64_t sum = 0;
      for (int k = 0; k < 8; ++k) sum += src.bordered_depth[bordered_index(src, ix[k & 1], iy[(k >> 1) & 1], 0)];
      dst.bordered_depth[bordered_index(dst, x, y, 0)] = static_cast<std::uint32_t>(tex::rne_shift64(sum, 3));
    }
  dst.depth_texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height));
  std::size_t o = 0;
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x) dst.depth_texels[o++] = dst.bordered_depth[bordered_index(dst, x, y, 0)];
  return dst;
}

// The 2×2 mean of a depth level: rne((a + b + c + d) / 4) of 32-bit values, exact in 64 bits.
TexImage halve_depth(const TexImage& src) {
  TexImage dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.depth_texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height));
  const int dx = src.width > 1 ? 1 : 0;
  const int dy = src.height > 1 ? 1 : 0;
  for (int y = 0; y < dst.height; ++y) {
    const int y0 = dy ? 2 * y : 0;
    for (int x = 0; x < dst.width; ++x) {
      const int x0 = dx ? 2 * x : 0;
      const std::uint64_t sum = std::uint64_t{src.depth_at(x0, y0)} + src.depth_at(x0 + dx, y0) + src.depth_at(x0, y0 + dy) + src.depth_at(x0 + dx, y0 + dy);
      dst.depth_texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(x)] =
          static_cast<std::uint32_t>(tex::rne_shift64(sum, 2));
    }
  }
  return dst;
}

TexImage halve(const TexImage& src) {
  TexImage dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height));
  const int dx = src.width > 1 ? 1 : 0;
  const int dy = src.height > 1 ? 1 : 0;
  for (int y = 0; y < dst.height; ++y) {
    const int y0 = dy ? 2 * y : 0;
    for (int x = 0; x < dst.width; ++x) {
      const int x0 = dx ? 2 * x : 0;
      const Rgba8 a = src.at(x0, y0), b = src.at(x0 + dx, y0), c = src.at(x0, y0 + dy), d = src.at(x0 + dx, y0 + dy);
      dst.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(x)] = {
          mean4(a.r, b.r, c.r, d.r), mean4(a.g, b.g, c.g, d.g), mean4(a.b, b.b, c.b, d.b), mean4(a.a, b.a, c.a, d.a)};
    }
  }
  return dst;
}

}  // namespace

Rgba8 TexImage::outside(int i, int j, int k, Rgba8 border_color) const {
  if (border_axes == 0 || i < -1 || i > width) return border_color;
  if (border_axes >= 2 && (j < -1 || j > height)) return border_color;
  if (border_axes == 3 && (k < -1 || k > depth)) return border_color;
  return bordered[bordered_index(*this, i, j, k)];
}

std::vector<Rgba8> TexImage::with_border() const { return border_axes == 0 ? texels : bordered; }

std::uint32_t TexImage::outside_depth(int i, int j, std::uint32_t border_depth) const {
  if (border_axes == 0 || i < -1 || i > width) return border_depth;
  if (border_axes >= 2 && (j < -1 || j > height)) return border_depth;
  return bordered_depth[bordered_index(*this, i, j, 0)];
}

std::vector<std::uint32_t> TexImage::depth_with_border() const { return border_axes == 0 ? depth_texels : bordered_depth; }

void TexImage::set_depth(int i, int j, std::uint32_t v) {
  if (i >= 0 && j >= 0 && i < width && j < height)
    depth_texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)] = v;
  if (border_axes != 0) bordered_depth[bordered_index(*this, i, j, 0)] = v;
}

TexImage TexImage::from_bordered_depth(int w, int h, int axes, std::vector<std::uint32_t> image) {
  if (axes < 1 || axes > 2 || w < 1 || h < 1 || (axes < 2 && h != 1))
    throw std::invalid_argument("TexImage::from_bordered_depth: sizes or axes out of range");
  TexImage img;
  img.width = w, img.height = h, img.border_axes = axes;
  if (image.size() != bordered_count(img)) throw std::invalid_argument("TexImage::from_bordered_depth: image size does not match");
  img.bordered_depth = std::move(image);
  img.depth_texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  std::size_t o = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.depth_texels[o++] = img.bordered_depth[bordered_index(img, x, y, 0)];
  return img;
}

void TexImage::set(int i, int j, int k, Rgba8 v) {
  if (i >= 0 && j >= 0 && k >= 0 && i < width && j < height && k < depth)
    texels[(static_cast<std::size_t>(k) * static_cast<std::size_t>(height) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i)] = v;
  if (border_axes != 0) bordered[bordered_index(*this, i, j, k)] = v;
}

TexImage TexImage::from_bordered(int w, int h, int d, int axes, std::vector<Rgba8> image) {
  if (axes < 1 || axes > 3 || w < 1 || h < 1 || d < 1 || (axes < 2 && h != 1) || (axes < 3 && d != 1))
    throw std::invalid_argument("TexImage::from_bordered: sizes or axes out of range");
  TexImage img;
  img.width = w, img.height = h, img.depth = d, img.border_axes = axes;
  if (image.size() != bordered_count(img)) throw std::invalid_argument("TexImage::from_bordered: image size does not match");
  img.bordered = std::move(image);
  img.texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d));
  std::size_t o = 0;
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.texels[o++] = img.bordered[bordered_index(img, x, y, z)];
  return img;
}

Texture Texture::make_2d(BaseFormat format, std::vector<TexImage> levels) {
  if (levels.empty()) throw std::invalid_argument("make_2d: no levels");
  for (const TexImage& img : levels) check_image(img, false, 2, "make_2d");
  Texture t;
  t.target_ = TextureTarget::Texture2D;
  t.format_ = format;
  t.faces_[0] = std::move(levels);
  t.pack();
  return t;
}

Texture Texture::make_1d(BaseFormat format, std::vector<TexImage> levels) {
  if (levels.empty()) throw std::invalid_argument("make_1d: no levels");
  for (const TexImage& img : levels) {
    check_image(img, false, 1, "make_1d");
    if (img.height != 1) throw std::invalid_argument("make_1d: a level of height other than 1");
  }
  Texture t;
  t.target_ = TextureTarget::Texture1D;
  t.format_ = format;
  t.faces_[0] = std::move(levels);
  return t;
}

Texture Texture::make_depth_2d(std::vector<TexImage> levels) {
  if (levels.empty()) throw std::invalid_argument("make_depth_2d: no levels");
  for (const TexImage& img : levels) check_image(img, false, 2, "make_depth_2d", true);
  Texture t;
  t.target_ = TextureTarget::Texture2D;
  t.format_ = BaseFormat::Luminance;
  t.depth_ = true;
  t.faces_[0] = std::move(levels);
  return t;
}

Texture Texture::make_depth_1d(std::vector<TexImage> levels) {
  if (levels.empty()) throw std::invalid_argument("make_depth_1d: no levels");
  for (const TexImage& img : levels) {
    check_image(img, false, 1, "make_depth_1d", true);
    if (img.height != 1) throw std::invalid_argument("make_depth_1d: a level of height other than 1");
  }
  Texture t;
  t.target_ = TextureTarget::Texture1D;
  t.format_ = BaseFormat::Luminance;
  t.depth_ = true;
  t.faces_[0] = std::move(levels);
  return t;
}

BaseFormat sampled_format(const Texture& tex, const SamplerState& s) {
  if (!tex.is_depth()) return tex.format();
  switch (s.depth_mode) {
    case DepthMode::Intensity: return BaseFormat::Intensity;
    case DepthMode::Alpha: return BaseFormat::Alpha;
    case DepthMode::Luminance: break;
  }
  return BaseFormat::Luminance;
}

Texture Texture::make_3d(BaseFormat format, std::vector<TexImage> levels) {
  if (levels.empty()) throw std::invalid_argument("make_3d: no levels");
  for (const TexImage& img : levels) check_image_3d(img);
  Texture t;
  t.target_ = TextureTarget::Texture3D;
  t.format_ = format;
  t.faces_[0] = std::move(levels);
  return t;
}

void Texture::pack() {
  packed_.clear();
  const auto& levels = faces_[0];
  if (depth_ || target_ != TextureTarget::Texture2D || levels.size() > static_cast<std::size_t>(kMaxPackedLevels)) return;
  std::size_t total = 0;
  for (const TexImage& img : levels) {
    if (!std::has_single_bit(static_cast<unsigned>(img.width)) || !std::has_single_bit(static_cast<unsigned>(img.height))) return;
    total += static_cast<std::size_t>(img.width + 1) * static_cast<std::size_t>(img.height + 1);
  }
  // Levels are at most 16384² and a POT chain sums to < 4/3 of level 0: far below 2^32 texels
  // for any texture a 64-bit address space holds, but check rather than assume.
  if (total > std::uint32_t{0xFFFFFFFF}) return;
  packed_.reserve(total);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const TexImage& img = levels[i];
    packed_offset_[i] = static_cast<std::uint32_t>(packed_.size());
    for (int y = 0; y <= img.height; ++y)
      for (int x = 0; x <= img.width; ++x) packed_.push_back(img.at(x % img.width, y % img.height));
  }
}

Texture Texture::make_cube(BaseFormat format, std::array<std::vector<TexImage>, 6> faces) {
  for (const auto& levels : faces) {
    if (levels.empty()) throw std::invalid_argument("make_cube: a face has no levels");
    for (const TexImage& img : levels) check_image(img, true, 2, "make_cube");
  }
  Texture t;
  t.target_ = TextureTarget::CubeMap;
  t.format_ = format;
  t.faces_ = std::move(faces);
  return t;
}

void Texture::generate_mipmaps() {
  for (int f = 0; f < face_count(); ++f) {
    auto& levels = faces_[f];
    levels.resize(1);
    if (target_ == TextureTarget::Texture3D) {
      while (levels.back().width > 1 || levels.back().height > 1 || levels.back().depth > 1)
        levels.push_back(levels.back().border_axes ? halve_bordered(levels.back()) : halve_3d(levels.back()));
      continue;
    }
    while (levels.back().width > 1 || levels.back().height > 1)
      levels.push_back(depth_ ? (levels.back().border_axes ? halve_depth_bordered(levels.back()) : halve_depth(levels.back()))
                       : levels.back().border_axes ? halve_bordered(levels.back())
                                                   : halve(levels.back()));
  }
  pack();
}

bool Texture::complete(const SamplerState& s) const {
  const int base = s.base_level;
  if (base < 0) return false;
  for (int f = 0; f < face_count(); ++f)
    if (base >= level_count(f)) return false;
  const TexImage& b = level(base, 0);
  if (target_ == TextureTarget::CubeMap) {
    for (int f = 0; f < 6; ++f) {
      const TexImage& img = level(base, f);
      if (img.width != img.height || img.width != b.width || img.border_axes != b.border_axes) return false;
    }
  }
  if (!is_mipmap(s.min_filter)) return true;
  if (base > s.max_level) return false;
  const int q = std::min(floor_log2(std::max({b.width, b.height, b.depth})) + base, s.max_level);
  for (int f = 0; f < face_count(); ++f) {
    for (int i = base + 1; i <= q; ++i) {
      if (i >= level_count(f)) return false;
      const TexImage& img = level(i, f);
      if (img.width != std::max(1, b.width >> (i - base)) || img.height != std::max(1, b.height >> (i - base)) ||
          img.depth != std::max(1, b.depth >> (i - base)) || img.border_axes != b.border_axes)
        return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Sampling
// ---------------------------------------------------------------------------------------------

namespace {

using tex::kHalf;
using tex::kOne;

// A float coordinate may be any value; these bounds keep 256·N·s exact and small. Beyond
// |s| = 2^20 the coordinate is first reduced by its period (REPEAT 1, MIRRORED_REPEAT 2: exact,
// and an even integer shift of 256·N·s commutes with round-to-even) or clamped to -1 or 2 (the
// clamping modes clamp it into [-1/2N, 1 + 1/2N] anyway). Non-finite coordinates count as 0.
constexpr double kDirectLimit = 1048576.0;  // 2^20: 2^20 · 256 · 16384 = 2^42 < 2^51

double reduce(Wrap w, double s) {
  if (std::fabs(s) < kDirectLimit) return s;
  if (!std::isfinite(s)) return 0.0;
  switch (w) {
    case Wrap::Repeat: return s - std::floor(s);
    case Wrap::MirroredRepeat: return s - 2.0 * std::floor(s * 0.5);
    default: return s < 0 ? -1.0 : 2.0;
  }
}

std::int64_t mod(std::int64_t a, std::int64_t n) {
  const std::int64_t r = a % n;
  return r < 0 ? r + n : r;
}

std::int64_t clamp64(std::int64_t v, std::int64_t lo, std::int64_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

bool is_pot(int n) { return (n & (n - 1)) == 0; }

// One axis of a NEAREST lookup: the texel index i = ⌊u⌋, u = N·s wrapped as §3.8.7 says, and
// whether i is outside the image (then the border colour is read). u = N·s is exact in double.
struct NearestAxis {
  int i;
  bool outside;
};

NearestAxis nearest_axis(Wrap wrap, double s, int n) {
  const double x = s * n;
  const std::int64_t fl = tex::floor_i64(x);
  switch (wrap) {
    case Wrap::Repeat:
      return {static_cast<int>(is_pot(n) ? (fl & (n - 1)) : mod(fl, n)), false};
    case Wrap::MirroredRepeat: {
      // mirror(s)·N = m + frac(x) on even periods, 2N - m - frac(x) on odd ones (m = ⌊x⌋ mod 2N);
      // its floor is 2N - 1 - m, or 2N - m when x is an integer. Then CLAMP_TO_EDGE.
      std::int64_t m = mod(fl, 2 * static_cast<std::int64_t>(n));
      if (m >= n) m = 2 * static_cast<std::int64_t>(n) - m - (static_cast<double>(fl) == x ? 0 : 1);
      return {static_cast<int>(clamp64(m, 0, n - 1)), false};
    }
    case Wrap::Clamp:
    case Wrap::ClampToEdge:
      // CLAMP: s in [0, 1] with i = N - 1 at s = 1; CLAMP_TO_EDGE: u in [1/2, N - 1/2].
      return {static_cast<int>(clamp64(fl, 0, n - 1)), false};
    case Wrap::ClampToBorder: {
      // u in [-1/2, N + 1/2]; s = 1 exactly (u = N) still gives i = N - 1 (eq. 3.17 "s = 1").
      const std::int64_t i = x == static_cast<double>(n) ? n - 1 : clamp64(fl, -1, n);
      return {static_cast<int>(i), i < 0 || i >= n};
    }
  }
  return {0, false};
}

// One axis of a LINEAR lookup: u_fx = round(256·N·s) (ties to even), wrapped or clamped in
// that fixed-point domain (equivalent to GL's wrap of s because every bound is an integer in
// 1/256 units and rounding is monotonic and symmetric), then x = u_fx - 128, i0 = x >> 8,
// i1 = i0 + 1, weight of i1 = x & 255.
struct LinearAxis {
  int i0, i1;
  std::uint32_t w1;  // weight of i1 in 1/256; i0 gets 256 - w1
  bool out0, out1;
};

LinearAxis linear_axis(Wrap wrap, double s, int n) {
  const std::int64_t p = static_cast<std::int64_t>(n) << tex::kFracBits;
  std::int64_t u = tex::round_even(s * static_cast<double>(p));
  switch (wrap) {
    case Wrap::Repeat: u = is_pot(n) ? (u & (p - 1)) : mod(u, p); break;
    case Wrap::MirroredRepeat:
      u = mod(u, 2 * p);
      if (u > p) u = 2 * p - u;
      u = clamp64(u, kHalf, p - kHalf);
      break;
    case Wrap::Clamp: u = clamp64(u, 0, p); break;
    case Wrap::ClampToEdge: u = clamp64(u, kHalf, p - kHalf); break;
    case Wrap::ClampToBorder: u = clamp64(u, -kHalf, p + kHalf); break;
  }
  const int x = static_cast<int>(u) - kHalf;
  LinearAxis a{};
  a.i0 = x >> tex::kFracBits;  // arithmetic shift: floor
  a.i1 = a.i0 + 1;
  a.w1 = static_cast<std::uint32_t>(x & (kOne - 1));
  if (wrap == Wrap::Repeat) {
    if (a.i0 < 0) a.i0 += n;
    if (a.i1 >= n) a.i1 -= n;
  } else {
    // CLAMP_TO_EDGE and MIRRORED_REPEAT reach i1 = N only with weight 0.
    a.out0 = a.i0 < 0 || a.i0 >= n;
    a.out1 = a.i1 < 0 || a.i1 >= n;
  }
  return a;
}

// Everything about a (texture, sampler) pair that does not depend on the fragment.
struct Setup {
  const Texture* tex = nullptr;
  bool cube = false;
  bool three_d = false;  // filtered in s, t and r
  bool usable = false;      // the base level exists on every face
  bool need_lambda = false;  // false when both filters are the same non-mipmap filter
  Filter min_filter{}, mag_filter{};
  Wrap wrap_s{}, wrap_t{}, wrap_r{};
  Rgba8 border{};
  int base = 0, q = 0;  // levels base..q (q clamped to the levels that exist)
  std::int32_t bias_fx = 0, min_fx = 0, max_fx = 0, c_fx = 0;
  // Depth textures: which sampler variant (sample_span() picks it once), the mode, the border's
  // depth and the compare function.
  bool depth = false, compare = false;
  DepthMode depth_mode = DepthMode::Luminance;
  std::uint32_t border_depth = 0;
  CompareFunc compare_func = CompareFunc::Lequal;
};

Setup prepare(const Texture& t, const SamplerState& s) {
  Setup st;
  st.tex = &t;
  st.cube = t.target() == TextureTarget::CubeMap;
  st.three_d = t.target() == TextureTarget::Texture3D;
  st.min_filter = s.min_filter;
  st.mag_filter = s.mag_filter;
  st.wrap_s = s.wrap_s;
  st.wrap_t = s.wrap_t;
  st.wrap_r = s.wrap_r;
  st.border = s.border_color;
  st.depth = t.is_depth();
  st.compare = st.depth && s.compare;
  st.depth_mode = s.depth_mode;
  st.border_depth = s.border_depth;
  st.compare_func = s.compare_func;
  st.base = s.base_level;
  st.usable = st.base >= 0;
  int last = 1 << 30;
  for (int f = 0; f < t.face_count() && st.usable; ++f) {
    if (st.base >= t.level_count(f)) st.usable = false;
    last = std::min(last, t.level_count(f) - 1);
  }
  if (!st.usable) return st;
  const TexImage& b = t.level(st.base, 0);
  st.q = std::min({floor_log2(std::max({b.width, b.height, b.depth})) + st.base, s.max_level, last});
  if (st.q < st.base) st.q = st.base;
  st.need_lambda = !(s.min_filter == s.mag_filter && !is_mipmap(s.min_filter));
  const double bias_limit = static_cast<double>(kMaxTextureLodBias);
  st.bias_fx = tex::quantize_lod_param(s.lod_bias, bias_limit);
  st.min_fx = tex::quantize_lod_param(s.min_lod, tex::kLodParamLimit);
  st.max_fx = tex::quantize_lod_param(s.max_lod, tex::kLodParamLimit);
  const bool half = s.mag_filter == Filter::Linear &&
                    (s.min_filter == Filter::NearestMipmapNearest || s.min_filter == Filter::NearestMipmapLinear);
  st.c_fx = half ? kHalf : 0;
  return st;
}

double finite_or_zero(float v) { return std::isnan(v) ? 0.0 : static_cast<double>(v); }

// The face coordinates of a cube map lookup (§3.8.6, table 3.20) and their derivatives.
struct FaceCoord {
  int face = 0;
  float s = 0.5f, t = 0.5f;
  double dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
};

// Major axis with llvmpipe's ties: z when |z| >= max(|x|, |y|), else x when |x| > |y|, else y;
// the positive face when the major component is >= 0. s = (float)(0.5·(sc/|ma| + 1)) in double;
// ∂s = 0.5·(∂sc·|ma| - sc·∂|ma|)/|ma|² by the quotient rule. The zero direction reads +Z at
// its centre.
FaceCoord cube_face(const TexCoord& tc) {
  const double rx = std::isfinite(tc.s) ? tc.s : 0.0, ry = std::isfinite(tc.t) ? tc.t : 0.0,
               rz = std::isfinite(tc.r) ? tc.r : 0.0;
  const double ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  // (value, x-derivative, y-derivative) of sc, tc and ma.
  double sc[3], tcv[3], ma[3];
  const double dx[3] = {finite_or_zero(tc.dsdx), finite_or_zero(tc.dtdx), finite_or_zero(tc.drdx)};
  const double dy[3] = {finite_or_zero(tc.dsdy), finite_or_zero(tc.dtdy), finite_or_zero(tc.drdy)};
  const double r[3] = {rx, ry, rz};
  auto set = [&](double* out, int axis, double sign) {
    out[0] = sign * r[axis];
    out[1] = sign * dx[axis];
    out[2] = sign * dy[axis];
  };
  FaceCoord fc;
  if (az >= std::max(ax, ay)) {
    const bool pos = rz >= 0;
    fc.face = pos ? 4 : 5;
    set(sc, 0, pos ? 1.0 : -1.0);
    set(tcv, 1, -1.0);
    set(ma, 2, 1.0);
  } else if (ax > ay) {
    const bool pos = rx >= 0;
    fc.face = pos ? 0 : 1;
    set(sc, 2, pos ? -1.0 : 1.0);
    set(tcv, 1, -1.0);
    set(ma, 0, 1.0);
  } else {
    const bool pos = ry >= 0;
    fc.face = pos ? 2 : 3;
    set(sc, 0, 1.0);
    set(tcv, 2, pos ? 1.0 : -1.0);
    set(ma, 1, 1.0);
  }
  const double m = std::fabs(ma[0]);
  if (m == 0) return fc;
  const double sgn = ma[0] < 0 ? -1.0 : 1.0;
  const double dmx = sgn * ma[1], dmy = sgn * ma[2];
  fc.s = static_cast<float>(0.5 * (sc[0] / m + 1.0));
  fc.t = static_cast<float>(0.5 * (tcv[0] / m + 1.0));
  const double m2 = m * m;
  fc.dsdx = 0.5 * (sc[1] * m - sc[0] * dmx) / m2;
  fc.dsdy = 0.5 * (sc[2] * m - sc[0] * dmy) / m2;
  fc.dtdx = 0.5 * (tcv[1] * m - tcv[0] * dmx) / m2;
  fc.dtdy = 0.5 * (tcv[2] * m - tcv[0] * dmy) / m2;
  return fc;
}

// ρ² = max((∂u/∂x)² + (∂v/∂x)², (∂u/∂y)² + (∂v/∂y)²), u = w·s, v = h·t (eq. 3.18, the exact
// form), in double; NaN derivatives count as 0.
double rho2(double dsdx, double dtdx, double dsdy, double dtdy, int w, int h) {
  auto z = [](double v) { return std::isnan(v) ? 0.0 : v; };
  const double ux = z(dsdx) * w, vx = z(dtdx) * h, uy = z(dsdy) * w, vy = z(dtdy) * h;
  const double rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
  return rx < ry ? ry : rx;
}

// The 3D form: the terms (∂w/∂x)², (∂w/∂y)² of w = d·r join the sums (eq. 3.18).
double rho2_3d(const TexCoord& tc, const TexImage& b) {
  auto z = [](double v) { return std::isnan(v) ? 0.0 : v; };
  const double ux = z(tc.dsdx) * b.width, vx = z(tc.dtdx) * b.height, wx = z(tc.drdx) * b.depth;
  const double uy = z(tc.dsdy) * b.width, vy = z(tc.dtdy) * b.height, wy = z(tc.drdy) * b.depth;
  const double rx = (ux * ux + vx * vx) + wx * wx, ry = (uy * uy + vy * vy) + wy * wy;
  return rx < ry ? ry : rx;
}

struct Accum {
  std::uint32_t c[4];
};

Rgba8 fetch(const TexImage& img, int i, int j) {
  return img.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(i)];
}

Rgba8 nearest_texel(const Setup& st, const TexImage& img, double s, double t) {
  const NearestAxis a = nearest_axis(st.wrap_s, s, img.width);
  const NearestAxis b = nearest_axis(st.wrap_t, t, img.height);
  if (a.outside || b.outside) return img.outside(a.i, b.i, 0, st.border);
  return fetch(img, a.i, b.i);
}

// A point of a lookup: (s, t) and, in a 3D texture, r.
struct Point {
  double s = 0, t = 0, r = 0;
};

Rgba8 nearest_texel_3d(const Setup& st, const TexImage& img, const Point& p) {
  const NearestAxis a = nearest_axis(st.wrap_s, p.s, img.width);
  const NearestAxis b = nearest_axis(st.wrap_t, p.t, img.height);
  const NearestAxis c = nearest_axis(st.wrap_r, p.r, img.depth);
  if (a.outside || b.outside || c.outside) return img.outside(a.i, b.i, c.i, st.border);
  return img.at(a.i, b.i, c.i);
}

// The bilinear numerator Σ w_ij·τ_ij per channel, weights in 1/65536 (sum 65536), so each
// channel is <= 255·2^16 < 2^24.
Accum linear_sum(const Setup& st, const TexImage& img, double s, double t) {
  const LinearAxis a = linear_axis(st.wrap_s, s, img.width);
  const LinearAxis b = linear_axis(st.wrap_t, t, img.height);
  const Rgba8 t00 = (a.out0 || b.out0) ? img.outside(a.i0, b.i0, 0, st.border) : fetch(img, a.i0, b.i0);
  const Rgba8 t10 = (a.out1 || b.out0) ? img.outside(a.i1, b.i0, 0, st.border) : fetch(img, a.i1, b.i0);
  const Rgba8 t01 = (a.out0 || b.out1) ? img.outside(a.i0, b.i1, 0, st.border) : fetch(img, a.i0, b.i1);
  const Rgba8 t11 = (a.out1 || b.out1) ? img.outside(a.i1, b.i1, 0, st.border) : fetch(img, a.i1, b.i1);
  const std::uint32_t a1 = a.w1, a0 = kOne - a1, b1 = b.w1, b0 = kOne - b1;
  const std::uint32_t w00 = a0 * b0, w10 = a1 * b0, w01 = a0 * b1, w11 = a1 * b1;
  Accum r;
  r.c[0] = w00 * t00.r + w10 * t10.r + w01 * t01.r + w11 * t11.r;
  r.c[1] = w00 * t00.g + w10 * t10.g + w01 * t01.g + w11 * t11.g;
  r.c[2] = w00 * t00.b + w10 * t10.b + w01 * t01.b + w11 * t11.b;
  r.c[3] = w00 * t00.a + w10 * t10.a + w01 * t01.a + w11 * t11.a;
  return r;
}

// The trilinear numerator of a 3D level: Σ w_ijk·τ_ijk over the eight texels, weights
// (256 − α or α)(256 − β or β)(256 − γ or γ) in 1/2^24 (sum 2^24), so each channel is
// <= 255·2^24 < 2^32.
Accum linear_sum_3d(const Setup& st, const TexImage& img, const Point& p) {
  const LinearAxis ax[3] = {linear_axis(st.wrap_s, p.s, img.width), linear_axis(st.wrap_t, p.t, img.height),
                            linear_axis(st.wrap_r, p.r, img.depth)};
  Accum r{{0, 0, 0, 0}};
  for (int k = 0; k < 8; ++k) {
    std::uint32_t w = 1;
    int idx[3];
    bool out = false;
    for (int a = 0; a < 3; ++a) {
      const bool hi = (k >> a) & 1;
      w *= hi ? ax[a].w1 : kOne - ax[a].w1;
      idx[a] = hi ? ax[a].i1 : ax[a].i0;
      out = out || (hi ? ax[a].out1 : ax[a].out0);
    }
    if (w == 0) continue;  // adds nothing
    const Rgba8 t = out ? img.outside(idx[0], idx[1], idx[2], st.border) : img.at(idx[0], idx[1], idx[2]);
    r.c[0] += w * t.r, r.c[1] += w * t.g, r.c[2] += w * t.b, r.c[3] += w * t.a;
  }
  return r;
}

Rgba8 round_accum(const Accum& n, int bits) {
  return {static_cast<std::uint8_t>(tex::rne_shift(n.c[0], bits)), static_cast<std::uint8_t>(tex::rne_shift(n.c[1], bits)),
          static_cast<std::uint8_t>(tex::rne_shift(n.c[2], bits)), static_cast<std::uint8_t>(tex::rne_shift(n.c[3], bits))};
}

Rgba8 nearest_at(const Setup& st, const TexImage& img, const Point& p) {
  return st.three_d ? nearest_texel_3d(st, img, p) : nearest_texel(st, img, p.s, p.t);
}

Rgba8 single_level(const Setup& st, const TexImage& img, bool linear, const Point& p) {
  if (!linear) return nearest_at(st, img, p);
  if (st.three_d) return round_accum(linear_sum_3d(st, img, p), 3 * tex::kFracBits);
  return round_accum(linear_sum(st, img, p.s, p.t), 2 * tex::kFracBits);
}

// τ = ((256 - f)·τ1 + f·τ2) / 256 (eq. 3.25 with an 8-bit fraction of λ), one rounding: for
// LINEAR levels the numerators are in 1/2^24 (<= 255·2^24 < 2^32), for NEAREST in 1/2^8; a 3D
// level's trilinear numerators are in 1/2^24 too, so their blend is in 1/2^32 and needs 64 bits.
Rgba8 two_levels(const Setup& st, const TexImage& l1, const TexImage& l2, bool linear, std::uint32_t f, const Point& p) {
  const std::uint32_t f1 = kOne - f;
  if (!linear) {
    const Rgba8 a = nearest_at(st, l1, p), b = nearest_at(st, l2, p);
    const Accum n{{f1 * a.r + f * b.r, f1 * a.g + f * b.g, f1 * a.b + f * b.b, f1 * a.a + f * b.a}};
    return round_accum(n, tex::kFracBits);
  }
  if (st.three_d) {
    const Accum a = linear_sum_3d(st, l1, p), b = linear_sum_3d(st, l2, p);
    std::uint8_t c[4];
    for (int k = 0; k < 4; ++k)
      c[k] = static_cast<std::uint8_t>(tex::rne_shift64(std::uint64_t{f1} * a.c[k] + std::uint64_t{f} * b.c[k], 4 * tex::kFracBits));
    return {c[0], c[1], c[2], c[3]};
  }
  const Accum a = linear_sum(st, l1, p.s, p.t), b = linear_sum(st, l2, p.s, p.t);
  Accum n;
  for (int c = 0; c < 4; ++c) n.c[c] = f1 * a.c[c] + f * b.c[c];
  return round_accum(n, 3 * tex::kFracBits);
}

// ---- depth textures ------------------------------------------------------------------------
//
// A level's filtered value is a numerator N over 2^bits (bits = 0 NEAREST, 16 LINEAR, 8 or 24 after
// blending two levels with the 8-bit fraction of λ): of depth units (k / (2^32 − 1)) without
// compare, of 0/1 comparison results with it. N < 2^56 in every case.

// The comparison r FUNC D_t of one texel (§3.8.14) in depth units: r is clamped to [0, 1] (NaN
// counts as 0) and converted to D_r = round(r·(2^32 − 1)), exactly, ties to even, so that
// r FUNC D_t is the integer comparison D_r FUNC d. Per texel it is an interval test,
// pass(d) = (d ∈ [a, a + span]) XOR invert (unsigned wrap-around makes membership one compare),
// so the function is decided once per fragment.
struct ShadowRef {
  std::uint32_t a = 0, span = 0xFFFFFFFFu;
  bool invert = false;
};

inline std::uint32_t shadow_pass(const ShadowRef& z, std::uint32_t d) { return ((d - z.a) <= z.span) != z.invert ? 1u : 0u; }

// r = m·2^(e−24) with m a 24-bit integer, so r·(2^32 − 1) = n / 2^(24−e) with n = m·(2^32 − 1)
// below 2^56: D_r is n shifted right with the remainder rounded half to even. Below 2^-40 the
// product is below 2^-8 and D_r = 0.
std::uint32_t depth_of_r(float rf) {
  if (!(rf > 0.0f)) return 0;
  if (rf >= 1.0f) return 0xFFFFFFFFu;
  int e = 0;
  const double m = std::frexp(static_cast<double>(rf), &e);  // m in [1/2, 1), e <= 0
  const auto mi = static_cast<std::uint64_t>(std::ldexp(m, 24));
  const std::uint64_t n = mi * 0xFFFFFFFFull;
  const int sh = 24 - e;
  if (sh >= 64) return 0;
  std::uint64_t q = n >> sh;
  const std::uint64_t rem = n & ((std::uint64_t{1} << sh) - 1), half = std::uint64_t{1} << (sh - 1);
  if (rem > half || (rem == half && (q & 1) != 0)) ++q;
  return static_cast<std::uint32_t>(q);
}

ShadowRef shadow_ref(CompareFunc f, float r) {
  const std::uint32_t dr = depth_of_r(r);
  ShadowRef z;
  switch (f) {
    case CompareFunc::Lequal: z.a = dr, z.span = 0xFFFFFFFFu - dr; break;                  // dr <= d
    case CompareFunc::Gequal: z.a = 0, z.span = dr; break;                                  // dr >= d
    case CompareFunc::Less: z.a = 0, z.span = dr, z.invert = true; break;                   // !(dr >= d)
    case CompareFunc::Greater: z.a = dr, z.span = 0xFFFFFFFFu - dr, z.invert = true; break;  // !(dr <= d)
    case CompareFunc::Equal: z.a = dr, z.span = 0; break;
    case CompareFunc::Notequal: z.a = dr, z.span = 0, z.invert = true; break;
    case CompareFunc::Always: break;
    case CompareFunc::Never: z.invert = true; break;
  }
  return z;
}

template <bool kCompare>
std::uint64_t depth_texel_value(const ShadowRef& z, std::uint32_t d) {
  if constexpr (kCompare) return shadow_pass(z, d);
  else return d;
}

template <bool kCompare>
std::uint64_t depth_nearest(const Setup& st, const ShadowRef& z, const TexImage& img, double s, double t) {
  const NearestAxis a = nearest_axis(st.wrap_s, s, img.width);
  const NearestAxis b = nearest_axis(st.wrap_t, t, img.height);
  const std::uint32_t d = (a.outside || b.outside) ? img.outside_depth(a.i, b.i, st.border_depth) : img.depth_at(a.i, b.i);
  return depth_texel_value<kCompare>(z, d);
}

// Σ w_ij·v_ij with the colour path's weights in 1/65536: each texel compared first when
// kCompare (llvmpipe's order: compare the 2×2 texels, then filter the 0/1 results).
template <bool kCompare>
std::uint64_t depth_linear(const Setup& st, const ShadowRef& z, const TexImage& img, double s, double t) {
  const LinearAxis a = linear_axis(st.wrap_s, s, img.width);
  const LinearAxis b = linear_axis(st.wrap_t, t, img.height);
  auto v = [&](bool outside, int i, int j) {
    return depth_texel_value<kCompare>(z, outside ? img.outside_depth(i, j, st.border_depth) : img.depth_at(i, j));
  };
  const std::uint64_t a1 = a.w1, a0 = kOne - a1, b1 = b.w1, b0 = kOne - b1;
  return a0 * b0 * v(a.out0 || b.out0, a.i0, b.i0) + a1 * b0 * v(a.out1 || b.out0, a.i1, b.i0) + a0 * b1 * v(a.out0 || b.out1, a.i0, b.i1) +
         a1 * b1 * v(a.out1 || b.out1, a.i1, b.i1);
}

// 255·N / ((2^32 − 1)·2^bits), or with compare 255·N / 2^bits, rounded once, ties to even.
// 2^32 − 1 = 255 · 16843009, so the first is N / (16843009·2^bits).
template <bool kCompare>
std::uint8_t depth_round(std::uint64_t n, int bits) {
  if constexpr (kCompare) {
    return static_cast<std::uint8_t>(bits == 0 ? 255 * n : tex::rne_shift64(255 * n, bits));
  } else {
    const std::uint64_t den = std::uint64_t{16843009} << bits;
    std::uint64_t q = n / den;
    const std::uint64_t rem = n - q * den;
    if (2 * rem > den || (2 * rem == den && (q & 1) != 0)) ++q;
    return static_cast<std::uint8_t>(q);
  }
}

Rgba8 depth_place(DepthMode m, std::uint8_t v) {
  switch (m) {
    case DepthMode::Intensity: return {v, v, v, v};
    case DepthMode::Alpha: return {0, 0, 0, v};
    case DepthMode::Luminance: break;
  }
  return {v, v, v, 255};
}

enum class Kind : std::uint8_t { Color, Depth, Shadow };

template <Kind K>
Rgba8 one_level(const Setup& st, const ShadowRef& z, const TexImage& img, bool linear, const Point& p) {
  if constexpr (K == Kind::Color) {
    return single_level(st, img, linear, p);
  } else {
    constexpr bool c = K == Kind::Shadow;
    const std::uint64_t n = linear ? depth_linear<c>(st, z, img, p.s, p.t) : depth_nearest<c>(st, z, img, p.s, p.t);
    return depth_place(st.depth_mode, depth_round<c>(n, linear ? 2 * tex::kFracBits : 0));
  }
}

template <Kind K>
Rgba8 blend_levels(const Setup& st, const ShadowRef& z, const TexImage& l1, const TexImage& l2, bool linear, std::uint32_t f, const Point& p) {
  if constexpr (K == Kind::Color) {
    return two_levels(st, l1, l2, linear, f, p);
  } else {
    constexpr bool c = K == Kind::Shadow;
    const std::uint64_t f1 = kOne - f;
    const std::uint64_t n = linear ? f1 * depth_linear<c>(st, z, l1, p.s, p.t) + f * depth_linear<c>(st, z, l2, p.s, p.t)
                                   : f1 * depth_nearest<c>(st, z, l1, p.s, p.t) + f * depth_nearest<c>(st, z, l2, p.s, p.t);
    return depth_place(st.depth_mode, depth_round<c>(n, linear ? 3 * tex::kFracBits : tex::kFracBits));
  }
}

template <Kind K>
Rgba8 sample_one(const Setup& st, const TexCoord& tc) {
  if (!st.usable) return {};
  int face = 0;
  double s = 0, t = 0, dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
  Point p;
  if (st.cube) {
    const FaceCoord fc = cube_face(tc);
    face = fc.face;
    s = fc.s;
    t = fc.t;
    dsdx = fc.dsdx, dtdx = fc.dtdx, dsdy = fc.dsdy, dtdy = fc.dtdy;
  } else {
    s = tc.s;
    t = tc.t;
    dsdx = tc.dsdx, dtdx = tc.dtdx, dsdy = tc.dsdy, dtdy = tc.dtdy;
  }
  p.s = reduce(st.wrap_s, s);
  p.t = reduce(st.wrap_t, t);
  if (st.three_d) p.r = reduce(st.wrap_r, tc.r);
  const Texture& tex = *st.tex;
  ShadowRef z;
  if constexpr (K == Kind::Shadow) z = shadow_ref(st.compare_func, tc.r);

  bool minify = false;
  std::int32_t lambda = 0;
  if (st.need_lambda) {
    const TexImage& b = tex.level(st.base, face);
    const double r2 = st.three_d ? rho2_3d(tc, b) : rho2(dsdx, dtdx, dsdy, dtdy, b.width, b.height);
    lambda = tex::lambda_fx_from_rho2(r2) + st.bias_fx;
    lambda = std::min(std::max(lambda, st.min_fx), st.max_fx);
    minify = lambda > st.c_fx;
  }
  if (!minify) return one_level<K>(st, z, tex.level(st.base, face), st.mag_filter == Filter::Linear, p);
  switch (st.min_filter) {
    case Filter::Nearest: return one_level<K>(st, z, tex.level(st.base, face), false, p);
    case Filter::Linear: return one_level<K>(st, z, tex.level(st.base, face), true, p);
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest: {
      // eq. 3.23: d = base for λ <= 1/2, else ⌈base + λ + 1/2⌉ - 1 = base + ⌊(λ_fx + 127)/256⌋, at most q.
      int d = st.base;
      if (lambda > kHalf) d = static_cast<int>(std::min<std::int64_t>(st.base + ((static_cast<std::int64_t>(lambda) + kHalf - 1) >> tex::kFracBits), st.q));
      return one_level<K>(st, z, tex.level(d, face), st.min_filter == Filter::LinearMipmapNearest, p);
    }
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear: {
      // eq. 3.24: d1 = ⌊base + λ⌋, d2 = d1 + 1, or q for both once base + λ >= q.
      const bool linear = st.min_filter == Filter::LinearMipmapLinear;
      const std::int64_t whole = lambda >> tex::kFracBits;
      if (whole >= st.q - st.base) return one_level<K>(st, z, tex.level(st.q, face), linear, p);
      const int d1 = st.base + static_cast<int>(whole);
      const auto f = static_cast<std::uint32_t>(lambda & (kOne - 1));
      if (f == 0) return one_level<K>(st, z, tex.level(d1, face), linear, p);
      return blend_levels<K>(st, z, tex.level(d1, face), tex.level(d1 + 1, face), linear, f, p);
    }
  }
  return {};
}

}  // namespace

namespace {

template <Kind K>
void sample_loop(const Setup& st, bool one_d, const TexCoord* tc, std::size_t n, Rgba8* out) {
  if (one_d) {
    for (std::size_t i = 0; i < n; ++i) {
      TexCoord one = tc[i];
      one.t = 0.5f, one.dtdx = one.dtdy = 0.0f;
      out[i] = sample_one<K>(st, one);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = sample_one<K>(st, tc[i]);
}

}  // namespace

Rgba8 sample(const Texture& tex, const SamplerState& s, const TexCoord& tc) {
  Rgba8 out;
  sample_span(tex, s, &tc, 1, &out);
  return out;
}

bool repeat_pot_chain(const Texture& tex, const SamplerState& s, RepeatPotChain& out) {
  if (tex.target() != TextureTarget::Texture2D || !tex.packed() || s.wrap_s != Wrap::Repeat || s.wrap_t != Wrap::Repeat ||
      s.min_filter != Filter::LinearMipmapLinear || s.mag_filter != Filter::Linear)
    return false;
  const Setup st = prepare(tex, s);
  if (!st.usable || st.c_fx != 0 || st.q >= tex.level_count()) return false;
  RepeatPotChain c;
  c.texels = tex.packed();
  for (int i = 0; i < tex.level_count(); ++i) {
    c.offset[static_cast<std::size_t>(i)] = tex.packed_offset(i);
    c.w_log2[static_cast<std::size_t>(i)] = std::countr_zero(static_cast<unsigned>(tex.level(i).width));
    c.h_log2[static_cast<std::size_t>(i)] = std::countr_zero(static_cast<unsigned>(tex.level(i).height));
  }
  c.base = st.base;
  c.q = st.q;
  c.base_w = tex.level(st.base).width;
  c.base_h = tex.level(st.base).height;
  c.bias_fx = st.bias_fx;
  c.min_fx = st.min_fx;
  c.max_fx = st.max_fx;
  out = c;
  return true;
}

bool same_layout(const RepeatPotChain& a, const RepeatPotChain& b) {
  return a.offset == b.offset && a.w_log2 == b.w_log2 && a.h_log2 == b.h_log2 && a.base == b.base && a.q == b.q && a.base_w == b.base_w &&
         a.base_h == b.base_h && a.bias_fx == b.bias_fx && a.min_fx == b.min_fx && a.max_fx == b.max_fx;
}

void sample_span(const Texture& tex, const SamplerState& s, const TexCoord* tc, std::size_t n, Rgba8* out) {
  const Setup st = prepare(tex, s);
  const bool one_d = tex.target() == TextureTarget::Texture1D;
  if (st.compare) sample_loop<Kind::Shadow>(st, one_d, tc, n, out);
  else if (st.depth) sample_loop<Kind::Depth>(st, one_d, tc, n, out);
  else sample_loop<Kind::Color>(st, one_d, tc, n, out);
}

}  // namespace ffr
