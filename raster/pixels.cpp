// raster/pixels.cpp — GL's client pixel layouts (see pixels.h).
#include "raster/pixels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "raster/convert.h"
#include "raster/fixed.h"

namespace ffr::pixels {
namespace {

int element_size(Type t) {
  switch (t) {
    case Type::UnsignedByte: case Type::Byte: case Type::UnsignedByte332: case Type::UnsignedByte233Rev: return 1;
    case Type::UnsignedShort: case Type::Short: case Type::UnsignedShort565: case Type::UnsignedShort565Rev:
    case Type::UnsignedShort4444: case Type::UnsignedShort4444Rev: case Type::UnsignedShort5551:
    case Type::UnsignedShort1555Rev: return 2;
    default: return 4;
  }
}

// Bits per component of a packed type, in the order the format lists its components; `rev`
// puts the first component in the least significant bits.
struct Packing {
  std::array<int, 4> bits{};
  int count = 0;
  bool rev = false;
};
Packing packing(Type t) {
  switch (t) {
    case Type::UnsignedByte332: return {{3, 3, 2, 0}, 3, false};
    case Type::UnsignedByte233Rev: return {{3, 3, 2, 0}, 3, true};
    case Type::UnsignedShort565: return {{5, 6, 5, 0}, 3, false};
    case Type::UnsignedShort565Rev: return {{5, 6, 5, 0}, 3, true};
    case Type::UnsignedShort4444: return {{4, 4, 4, 4}, 4, false};
    case Type::UnsignedShort4444Rev: return {{4, 4, 4, 4}, 4, true};
    case Type::UnsignedShort5551: return {{5, 5, 5, 1}, 4, false};
    case Type::UnsignedShort1555Rev: return {{5, 5, 5, 1}, 4, true};
    case Type::UnsignedInt8888: return {{8, 8, 8, 8}, 4, false};
    case Type::UnsignedInt8888Rev: return {{8, 8, 8, 8}, 4, true};
    case Type::UnsignedInt1010102: return {{10, 10, 10, 2}, 4, false};
    case Type::UnsignedInt2101010Rev: return {{10, 10, 10, 2}, 4, true};
    default: return {};
  }
}

// The RGBA index of each of a format's components, in memory order.
std::array<int, 4> places(Format f) {
  switch (f) {
    case Format::Red: return {0, -1, -1, -1};
    case Format::Green: return {1, -1, -1, -1};
    case Format::Blue: return {2, -1, -1, -1};
    case Format::Alpha: return {3, -1, -1, -1};
    case Format::Rgb: return {0, 1, 2, -1};
    case Format::Rgba: return {0, 1, 2, 3};
    case Format::Bgr: return {2, 1, 0, -1};
    case Format::Bgra: return {2, 1, 0, 3};
    case Format::Abgr: return {3, 2, 1, 0};
    case Format::Luminance: return {0, -1, -1, -1};
    case Format::LuminanceAlpha: return {0, 3, -1, -1};
    default: return {0, -1, -1, -1};
  }
}

struct Layout {
  std::size_t group = 0;   // bytes per pixel
  std::size_t row = 0;     // bytes per row, after alignment
  std::size_t start = 0;   // bytes skipped before the first pixel
};

std::optional<Layout> layout(Format f, Type t, int w, int h, const Store& s) {
  const std::size_t es = static_cast<std::size_t>(element_size(t));
  const std::size_t n = is_packed(t) ? 1 : static_cast<std::size_t>(components(f));
  const std::size_t l = static_cast<std::size_t>(s.row_length > 0 ? s.row_length : w);
  const std::size_t a = static_cast<std::size_t>(s.alignment);
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max() / 4;
  if (l > kMax / (es * n + 1) || static_cast<std::size_t>(h) > kMax || static_cast<std::size_t>(s.skip_rows) > kMax) return std::nullopt;
  Layout L;
  L.group = es * n;
  const std::size_t bytes = es * n * l;
  L.row = es >= a ? bytes : a * ((bytes + a - 1) / a);  // GL 1.5 eq. 3.13
  if (L.row != 0 && static_cast<std::size_t>(s.skip_rows) + static_cast<std::size_t>(h) > kMax / L.row) return std::nullopt;
  L.start = static_cast<std::size_t>(s.skip_rows) * L.row + static_cast<std::size_t>(s.skip_pixels) * L.group;
  return L;
}

std::uint32_t load(const std::uint8_t* p, int size, bool swap) {
  std::uint8_t b[4] = {0, 0, 0, 0};
  std::memcpy(b, p, static_cast<std::size_t>(size));
  if (swap) {
    if (size == 2) std::swap(b[0], b[1]);
    if (size == 4) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
  }
  if (size == 1) return b[0];
  if (size == 2) {
    std::uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

void store(std::uint8_t* p, std::uint32_t v, int size, bool swap) {
  std::uint8_t b[4];
  if (size == 1) b[0] = static_cast<std::uint8_t>(v);
  if (size == 2) {
    const auto s16 = static_cast<std::uint16_t>(v);
    std::memcpy(b, &s16, 2);
  }
  if (size == 4) std::memcpy(b, &v, 4);
  if (swap) {
    if (size == 2) std::swap(b[0], b[1]);
    if (size == 4) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
  }
  std::memcpy(p, b, static_cast<std::size_t>(size));
}

std::uint8_t component_to_unorm8(std::uint32_t raw, Type t) {
  switch (t) {
    case Type::UnsignedByte: return static_cast<std::uint8_t>(raw);
    case Type::Byte: return convert::unorm8_from_signed(static_cast<std::int8_t>(raw), 8);
    case Type::UnsignedShort: return convert::unorm8_from_unsigned(raw, 16);
    case Type::Short: return convert::unorm8_from_signed(static_cast<std::int16_t>(raw), 16);
    case Type::UnsignedInt: return convert::unorm8_from_unsigned(raw, 32);
    case Type::Int: return convert::unorm8_from_signed(static_cast<std::int32_t>(raw), 32);
    case Type::Float: {
      float f;
      std::memcpy(&f, &raw, 4);
      return convert::unorm8_from_float(f);
    }
    default: return 0;
  }
}

std::uint32_t unorm8_to_component(std::uint8_t k, Type t) {
  switch (t) {
    case Type::UnsignedByte: return k;
    case Type::Byte: return static_cast<std::uint32_t>(convert::signed_from_unorm8(k, 8));
    case Type::UnsignedShort: return static_cast<std::uint32_t>(convert::unsigned_from_unorm8(k, 16));
    case Type::Short: return static_cast<std::uint32_t>(convert::signed_from_unorm8(k, 16));
    case Type::UnsignedInt: return static_cast<std::uint32_t>(convert::unsigned_from_unorm8(k, 32));
    case Type::Int: return static_cast<std::uint32_t>(convert::signed_from_unorm8(k, 32));
    case Type::Float: {
      const float f = convert::float_from_unorm8(k);
      std::uint32_t r;
      std::memcpy(&r, &f, 4);
      return r;
    }
    default: return 0;
  }
}

}  // namespace

int components(Format f) {
  switch (f) {
    case Format::Rgb: case Format::Bgr: return 3;
    case Format::Rgba: case Format::Bgra: case Format::Abgr: return 4;
    case Format::LuminanceAlpha: return 2;
    default: return 1;
  }
}

bool is_packed(Type t) { return t >= Type::UnsignedByte332; }

bool compatible(Format f, Type t) {
  if (!is_packed(t)) return true;
  const int n = packing(t).count;
  if (n == 3) return f == Format::Rgb;
  return f == Format::Rgba || f == Format::Bgra || f == Format::Abgr;
}

std::optional<std::size_t> extent(Format f, Type t, int w, int h, const Store& s) {
  if (w <= 0 || h <= 0) return std::size_t{0};
  const auto L = layout(f, t, w, h, s);
  if (!L) return std::nullopt;
  return L->start + (static_cast<std::size_t>(h) - 1) * L->row + static_cast<std::size_t>(w) * L->group;
}

std::optional<std::size_t> image_stride(Format f, Type t, int w, int h, const Store& s) {
  const auto L = layout(f, t, w, h, s);
  if (!L) return std::nullopt;
  const std::size_t rows = static_cast<std::size_t>(s.image_height > 0 ? s.image_height : std::max(h, 0));
  if (L->row != 0 && rows > std::numeric_limits<std::size_t>::max() / 4 / L->row) return std::nullopt;
  return rows * L->row;
}

std::optional<std::size_t> extent_3d(Format f, Type t, int w, int h, int d, const Store& s) {
  if (w <= 0 || h <= 0 || d <= 0) return std::size_t{0};
  const auto stride = image_stride(f, t, w, h, s);
  const auto last = extent(f, t, w, h, s);
  if (!stride || !last) return std::nullopt;
  const std::size_t images = static_cast<std::size_t>(s.skip_images) + static_cast<std::size_t>(d) - 1;
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max() / 4;
  if (*stride != 0 && images > (kMax - *last) / *stride) return std::nullopt;
  return images * *stride + *last;
}

void unpack(Format f, Type t, int w, int h, const void* data, const Store& s, Rgba8* out) {
  const auto L = layout(f, t, w, h, s);
  if (!L) return;
  const auto* base = static_cast<const std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  const auto pl = places(f);
  const int n = components(f);
  const Packing pk = packing(t);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = base + static_cast<std::size_t>(y) * L->row;
    for (int x = 0; x < w; ++x) {
      std::array<std::uint8_t, 4> c{0, 0, 0, 255};
      const std::uint8_t* px = row + static_cast<std::size_t>(x) * L->group;
      if (is_packed(t)) {
        const std::uint32_t v = load(px, es, s.swap_bytes);
        int shift = 0;
        for (int i = 0; i < pk.count; ++i) {
          const int ci = pk.rev ? i : pk.count - 1 - i;  // component ci occupies bits from `shift`
          const std::uint32_t field = (v >> shift) & ((1u << pk.bits[ci]) - 1);
          shift += pk.bits[ci];
          c[pl[ci]] = convert::unorm8_from_unsigned(field, pk.bits[ci]);
        }
      } else {
        for (int i = 0; i < n; ++i) c[pl[i]] = component_to_unorm8(load(px + i * es, es, s.swap_bytes), t);
      }
      if (f == Format::Luminance || f == Format::LuminanceAlpha) c[1] = c[2] = c[0];
      out[static_cast<std::size_t>(y) * w + x] = {c[0], c[1], c[2], c[3]};
    }
  }
}

void pack(Format f, Type t, int w, int h, const Rgba8* in, const Store& s, void* data) {
  const auto L = layout(f, t, w, h, s);
  if (!L) return;
  auto* base = static_cast<std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  const auto pl = places(f);
  const int n = components(f);
  const Packing pk = packing(t);
  for (int y = 0; y < h; ++y) {
    std::uint8_t* row = base + static_cast<std::size_t>(y) * L->row;
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = in[static_cast<std::size_t>(y) * w + x];
      std::array<std::uint8_t, 4> c{p.r, p.g, p.b, p.a};
      if (f == Format::Luminance || f == Format::LuminanceAlpha) {
        const int l = p.r + p.g + p.b;
        c[0] = static_cast<std::uint8_t>(l > 255 ? 255 : l);
      }
      std::uint8_t* px = row + static_cast<std::size_t>(x) * L->group;
      if (is_packed(t)) {
        std::uint32_t v = 0;
        int shift = 0;
        for (int i = 0; i < pk.count; ++i) {
          const int ci = pk.rev ? i : pk.count - 1 - i;
          v |= static_cast<std::uint32_t>(convert::unsigned_from_unorm8(c[pl[ci]], pk.bits[ci])) << shift;
          shift += pk.bits[ci];
        }
        store(px, v, es, s.swap_bytes);
      } else {
        for (int i = 0; i < n; ++i) store(px + i * es, unorm8_to_component(c[pl[i]], t), es, s.swap_bytes);
      }
    }
  }
}

void unpack_depth(Type t, int w, int h, const void* data, const Store& s, std::uint32_t* out) {
  const auto L = layout(Format::Depth, t, w, h, s);
  if (!L) return;
  const auto* base = static_cast<const std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = load(base + static_cast<std::size_t>(y) * L->row + static_cast<std::size_t>(x) * L->group, es, s.swap_bytes);
      std::uint32_t d = 0;
      auto from_unit = [](double u) { return depth_from_unit(u > 0.0 ? (u < 1.0 ? u : 1.0) : 0.0); };  // NaN -> 0
      switch (t) {
        case Type::UnsignedByte: d = convert::depth_from_unsigned(v, 8); break;
        case Type::UnsignedShort: d = convert::depth_from_unsigned(v, 16); break;
        case Type::UnsignedInt: d = v; break;
        case Type::Byte: d = from_unit(convert::unit_from_signed(static_cast<std::int8_t>(v), 8)); break;
        case Type::Short: d = from_unit(convert::unit_from_signed(static_cast<std::int16_t>(v), 16)); break;
        case Type::Int: d = from_unit(convert::unit_from_signed(static_cast<std::int32_t>(v), 32)); break;
        case Type::Float: {
          float f;
          std::memcpy(&f, &v, 4);
          d = from_unit(f);
          break;
        }
        default: break;
      }
      out[static_cast<std::size_t>(y) * w + x] = d;
    }
}

void unpack_stencil(Type t, int w, int h, const void* data, const Store& s, std::uint8_t* out) {
  const auto L = layout(Format::Stencil, t, w, h, s);
  if (!L) return;
  const auto* base = static_cast<const std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t v = load(base + static_cast<std::size_t>(y) * L->row + static_cast<std::size_t>(x) * L->group, es, s.swap_bytes);
      if (t == Type::Float) {
        float f;
        std::memcpy(&f, &v, 4);
        const double r = f == f ? std::round(std::clamp(static_cast<double>(f), -2147483648.0, 2147483647.0)) : 0.0;
        v = static_cast<std::uint32_t>(static_cast<std::int64_t>(r));
      }
      out[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(v & 0xFF);
    }
}

void pack_depth(Type t, int w, int h, const std::uint32_t* in, const Store& s, void* data) {
  const auto L = layout(Format::Depth, t, w, h, s);
  if (!L) return;
  auto* base = static_cast<std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t d = in[static_cast<std::size_t>(y) * w + x];
      std::uint32_t v = 0;
      switch (t) {
        case Type::UnsignedByte: v = static_cast<std::uint32_t>(convert::unsigned_from_depth(d, 8)); break;
        case Type::UnsignedShort: v = static_cast<std::uint32_t>(convert::unsigned_from_depth(d, 16)); break;
        case Type::UnsignedInt: v = d; break;
        case Type::Byte: v = static_cast<std::uint32_t>(convert::unsigned_from_depth(d, 8) >> 1); break;
        case Type::Short: v = static_cast<std::uint32_t>(convert::unsigned_from_depth(d, 16) >> 1); break;
        case Type::Int: v = d >> 1; break;
        case Type::Float: {
          const float fv = static_cast<float>(convert::unit_from_depth(d));
          std::memcpy(&v, &fv, 4);
          break;
        }
        default: break;
      }
      store(base + static_cast<std::size_t>(y) * L->row + static_cast<std::size_t>(x) * L->group, v, es, s.swap_bytes);
    }
}

void pack_stencil(Type t, int w, int h, const std::uint8_t* in, const Store& s, void* data) {
  const auto L = layout(Format::Stencil, t, w, h, s);
  if (!L) return;
  auto* base = static_cast<std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t k = in[static_cast<std::size_t>(y) * w + x];
      std::uint32_t v = k;
      if (t == Type::Float) {
        const float fv = k;
        std::memcpy(&v, &fv, 4);
      }
      store(base + static_cast<std::size_t>(y) * L->row + static_cast<std::size_t>(x) * L->group, v, es, s.swap_bytes);
    }
}

std::size_t bitmap_stride(int w, const BitmapStore& s) {
  const std::size_t bits = static_cast<std::size_t>(s.row_length > 0 ? s.row_length : w);
  const std::size_t a = static_cast<std::size_t>(s.alignment);
  return ((bits + 7) / 8 + a - 1) / a * a;
}

std::size_t bitmap_extent(int w, int h, const BitmapStore& s) {
  if (w <= 0 || h <= 0) return 0;
  const std::size_t last_bit = static_cast<std::size_t>(s.skip_pixels) + static_cast<std::size_t>(w) - 1;
  return (static_cast<std::size_t>(s.skip_rows) + static_cast<std::size_t>(h) - 1) * bitmap_stride(w, s) + last_bit / 8 + 1;
}

void unpack_bitmap(int w, int h, const void* data, const BitmapStore& s, std::uint8_t* out) {
  const auto* base = static_cast<const std::uint8_t*>(data);
  const std::size_t stride = bitmap_stride(w, s);
  for (int k = 0; k < h; ++k) {
    const std::uint8_t* row = base + (static_cast<std::size_t>(s.skip_rows) + static_cast<std::size_t>(k)) * stride;
    for (int j = 0; j < w; ++j) {
      const std::size_t bit = static_cast<std::size_t>(s.skip_pixels + j);
      const int shift = s.lsb_first ? static_cast<int>(bit % 8) : 7 - static_cast<int>(bit % 8);
      out[static_cast<std::size_t>(k) * static_cast<std::size_t>(w) + static_cast<std::size_t>(j)] = (row[bit / 8] >> shift) & 1;
    }
  }
}

void pack_bitmap(int w, int h, const std::uint8_t* in, const BitmapStore& s, void* data) {
  auto* base = static_cast<std::uint8_t*>(data);
  const std::size_t stride = bitmap_stride(w, s);
  for (int k = 0; k < h; ++k) {
    std::uint8_t* row = base + (static_cast<std::size_t>(s.skip_rows) + static_cast<std::size_t>(k)) * stride;
    for (int j = 0; j < w; ++j) {
      const std::size_t bit = static_cast<std::size_t>(s.skip_pixels + j);
      const int shift = s.lsb_first ? static_cast<int>(bit % 8) : 7 - static_cast<int>(bit % 8);
      const std::uint8_t m = static_cast<std::uint8_t>(1u << shift);
      if (in[static_cast<std::size_t>(k) * static_cast<std::size_t>(w) + static_cast<std::size_t>(j)]) row[bit / 8] |= m;
      else row[bit / 8] = static_cast<std::uint8_t>(row[bit / 8] & ~m);
    }
  }
}

bool PixelTransfer::color_identity() const {
  return !map_color && scale == std::array<float, 4>{1, 1, 1, 1} && bias == std::array<float, 4>{0, 0, 0, 0};
}

namespace {
// Component k through scale, bias, clamp and (map_color) its map, as 8 bits.
std::uint8_t transfer_component(const PixelTransfer& t, int c, std::uint8_t k) {
  float v = static_cast<float>(k) / 255.0f * t.scale[static_cast<std::size_t>(c)] + t.bias[static_cast<std::size_t>(c)];
  v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN -> 0
  if (t.map_color) {
    const std::vector<float>& m = t.rgba_maps[static_cast<std::size_t>(c)];
    const double pos = round_even(static_cast<double>(v) * static_cast<double>(m.size() - 1));  // exact product
    v = m[static_cast<std::size_t>(pos)];
  }
  return to_unorm8_unit(v);
}
std::uint8_t map_to_unorm8(const std::vector<float>& m, long long i) {
  return to_unorm8_unit(m[static_cast<std::size_t>(i & static_cast<long long>(m.size() - 1))]);
}
}  // namespace

void transfer_colors(const PixelTransfer& t, std::span<Rgba8> pixels) {
  if (t.color_identity()) return;
  std::uint8_t table[4][256];
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 256; ++k) table[c][k] = transfer_component(t, c, static_cast<std::uint8_t>(k));
  for (Rgba8& p : pixels) p = {table[0][p.r], table[1][p.g], table[2][p.b], table[3][p.a]};
}

Rgba8 transfer_color_reference(const PixelTransfer& t, Rgba8 p) {
  return {transfer_component(t, 0, p.r), transfer_component(t, 1, p.g), transfer_component(t, 2, p.b), transfer_component(t, 3, p.a)};
}

void transfer_depths(const PixelTransfer& t, std::span<std::uint32_t> depths) {
  if (t.depth_scale == 1.0f && t.depth_bias == 0.0f) return;
  for (std::uint32_t& d : depths) {
    const double v = convert::unit_from_depth(d) * static_cast<double>(t.depth_scale) + static_cast<double>(t.depth_bias);
    d = depth_from_unit(v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0);
  }
}

long long shifted_index(const PixelTransfer& t, long long index) {
  const int s = std::clamp(t.index_shift, -62, 62);
  // Left shifts as multiplications (of a value below 2^32, so no overflow), right ones arithmetic.
  const long long v = s >= 0 ? index * (1LL << std::min(s, 30)) : (index >> -s);
  return v + t.index_offset;
}

void transfer_stencil(const PixelTransfer& t, std::span<const long long> indices, std::uint8_t* out) {
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const long long v = shifted_index(t, indices[i]);
    if (t.map_stencil) {
      float m = t.stencil_map[static_cast<std::size_t>(v & static_cast<long long>(t.stencil_map.size() - 1))];
      if (!(m == m)) m = 0;  // a NaN entry (S_TO_S is stored as given) maps to 0
      out[i] = static_cast<std::uint8_t>(static_cast<long long>(round_even(std::clamp(static_cast<double>(m), -1e9, 1e9))) & 0xFF);
    } else {
      out[i] = static_cast<std::uint8_t>(v & 0xFF);
    }
  }
}

void indices_to_colors(const PixelTransfer& t, std::span<const long long> indices, Rgba8* out) {
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const long long v = shifted_index(t, indices[i]);
    out[i] = {map_to_unorm8(t.index_maps[0], v), map_to_unorm8(t.index_maps[1], v), map_to_unorm8(t.index_maps[2], v),
              map_to_unorm8(t.index_maps[3], v)};
  }
}

void unpack_indices(Type t, int w, int h, const void* data, const Store& s, long long* out) {
  const auto L = layout(Format::Stencil, t, w, h, s);
  if (!L) return;
  const auto* base = static_cast<const std::uint8_t*>(data) + L->start;
  const int es = element_size(t);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = load(base + static_cast<std::size_t>(y) * L->row + static_cast<std::size_t>(x) * L->group, es, s.swap_bytes);
      long long k = 0;
      switch (t) {
        case Type::Byte: k = static_cast<std::int8_t>(v); break;
        case Type::Short: k = static_cast<std::int16_t>(v); break;
        case Type::Int: k = static_cast<std::int32_t>(v); break;
        case Type::Float: {
          float f;
          std::memcpy(&f, &v, 4);
          k = f == f ? static_cast<long long>(std::round(std::clamp(static_cast<double>(f), -2147483648.0, 2147483647.0))) : 0;
          break;
        }
        default: k = v;
      }
      out[static_cast<std::size_t>(y) * w + x] = k;
    }
}

}  // namespace ffr::pixels
