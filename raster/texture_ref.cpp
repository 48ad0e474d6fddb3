// raster/texture_ref.cpp — the reference texel lookup (GL 1.5 §3.8.6 table 3.20, §3.8.7,
// §3.8.8 eqs. 3.17-3.25, §3.8.9) with the declared 1/256 quantisation, independent of
// raster/texture.cpp. See texture_ref.h for what it shares with the fast path (only the
// declared formats) and what it does not (all the arithmetic).
#include "raster/texture_ref.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ffr::ref {

namespace {

// A signed 128-bit integer (a GCC/Clang extension; __extension__ keeps -Wpedantic quiet).
__extension__ typedef __int128 Wide;

// Coordinates in exact fixed point: the value v is stored as v·2^64.
constexpr int kFix = 64;
constexpr Wide kFixOne = Wide{1} << kFix;

constexpr std::int32_t kLambdaInf = 1 << 26;

Wide floor_div_pow2(Wide v, int k) { return v >> k; }  // arithmetic shift = floor

// round(v / 2^k), ties to even, exactly.
Wide round_even_pow2(Wide v, int k) {
  const Wide q = floor_div_pow2(v, k);
  const Wide r = v - (q << k);
  const Wide half = Wide{1} << (k - 1);
  if (r > half || (r == half && (q & 1) != 0)) return q + 1;
  return q;
}

// s as an exact multiple of 2^-64. A float with 2^-40 <= |s| < 2^24 is such a multiple and
// needs < 88 bits. Outside that range s is replaced by a value that gives the same texel under
// every wrap mode: non-finite s by 0 (the declared rule); 0 < |s| < 2^-40 by ±2^-40 (the same
// side of 0, 256·N·s still rounds to 0 and N·s still floors to 0 or -1); |s| >= 2^24, which
// is an even integer (a float's significand has 24 bits), by 0 for REPEAT and MIRRORED_REPEAT
// (the same phase) and by ±2 for the clamping modes (beyond every clamp bound).
Wide to_fixed(float sf, Wrap w) {
  if (!std::isfinite(sf) || sf == 0.0f) return 0;
  const double s = sf;
  const double a = std::fabs(s);
  if (a < 0x1p-40) return s < 0 ? -(Wide{1} << 24) : (Wide{1} << 24);
  if (a >= 0x1p24) {
    if (w == Wrap::Repeat || w == Wrap::MirroredRepeat) return 0;
    return s < 0 ? -2 * kFixOne : 2 * kFixOne;
  }
  // s·2^64 is an integer below 2^88: split it into a high and a low part, each exact in double.
  const double scaled_hi = std::floor(std::ldexp(s, 24));  // ⌊s·2^24⌋, |.| < 2^48
  const double rest = std::ldexp(s, 24) - scaled_hi;       // in [0, 1), multiple of 2^-40
  return (static_cast<Wide>(scaled_hi) << 40) + static_cast<Wide>(std::ldexp(rest, 40));
}

// GL's wrap of one coordinate for a level of size n (§3.8.7), returned as U = n·s' in 2^-64
// texel units, so that u = U / 2^64:
//   REPEAT            s' = s - ⌊s⌋
//   MIRRORED_REPEAT   s' = frac(s) if ⌊s⌋ is even, 1 - frac(s) if odd; then as CLAMP_TO_EDGE
//   CLAMP             s' = clamp(s, 0, 1)
//   CLAMP_TO_EDGE     s' = clamp(s, 1/2n, 1 - 1/2n)    (u in [1/2, n - 1/2])
//   CLAMP_TO_BORDER   s' = clamp(s, -1/2n, 1 + 1/2n)   (u in [-1/2, n + 1/2])
Wide wrapped_u(Wrap w, Wide s, int n) {
  const Wide half = kFixOne / 2;
  const Wide nn = n;
  switch (w) {
    case Wrap::Repeat: {
      const Wide fl = floor_div_pow2(s, kFix);
      return nn * (s - (fl << kFix));
    }
    case Wrap::MirroredRepeat: {
      const Wide fl = floor_div_pow2(s, kFix);
      const Wide frac = s - (fl << kFix);
      const Wide m = (fl & 1) == 0 ? frac : kFixOne - frac;
      Wide u = nn * m;
      if (u < half) u = half;
      if (u > nn * kFixOne - half) u = nn * kFixOne - half;
      return u;
    }
    case Wrap::Clamp: {
      Wide u = nn * s;
      if (u < 0) u = 0;
      if (u > nn * kFixOne) u = nn * kFixOne;
      return u;
    }
    case Wrap::ClampToEdge: {
      Wide u = nn * s;
      if (u < half) u = half;
      if (u > nn * kFixOne - half) u = nn * kFixOne - half;
      return u;
    }
    case Wrap::ClampToBorder: {
      Wide u = nn * s;
      if (u < -half) u = -half;
      if (u > nn * kFixOne + half) u = nn * kFixOne + half;
      return u;
    }
  }
  return 0;
}

int wrap_index(Wrap w, Wide i, int n) {
  if (w == Wrap::Repeat) {
    Wide r = i % n;
    if (r < 0) r += n;
    return static_cast<int>(r);
  }
  return static_cast<int>(i);  // outside [0, n) reads the border
}

// The texel (i, j, k) of an image (§3.8.8). Without a border: the image's texel, or
// TEXTURE_BORDER_COLOR for an index outside it. With one (border width b = 1 on the level's
// border_axes axes): every texel, inside too, is read from the bordered image GL specified, in
// which index −b..size−1+b of a bordered axis is at index + b; an index beyond that reads the
// border colour; an axis without a border has one index, whatever the lookup asks.
Rgba8 texel(const TexImage& img, const SamplerState& s, const int (&ijk)[3]) {
  const auto [i, j, k] = ijk;
  if (img.border_axes == 0) {
    if (i < 0 || j < 0 || k < 0 || i >= img.width || j >= img.height || k >= img.depth) return s.border_color;
    return img.at(i, j, k);
  }
  const int sizes[3] = {img.width, img.height, img.depth};
  const int index[3] = {i, j, k};
  long long offset = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    if (a >= img.border_axes) break;  // this axis and the later ones have a single index
    if (index[a] < -1 || index[a] > sizes[a]) return s.border_color;
    offset += (index[a] + 1) * stride;
    stride *= sizes[a] + 2;
  }
  return img.bordered[static_cast<std::size_t>(offset)];
}

// The coordinates of one lookup: s, t and (3D textures, dims = 3) r, as exact fixed point.
struct Coords {
  Wide c[3] = {0, 0, 0};
  int dims = 2;
};

// The filtered value of one level, per channel, as an exact double in 8-bit units.
struct Value {
  double c[4] = {0, 0, 0, 0};
};

void add(Value& v, double weight, Rgba8 t) {
  v.c[0] += weight * t.r;
  v.c[1] += weight * t.g;
  v.c[2] += weight * t.b;
  v.c[3] += weight * t.a;
}

// NEAREST (eq. 3.17): i = ⌊u⌋, or n - 1 when s' = 1 (u = n); likewise j and (3D) k.
Value nearest(const TexImage& img, const SamplerState& s, const Coords& c) {
  int idx[3] = {0, 0, 0};
  const Wrap wraps[3] = {s.wrap_s, s.wrap_t, s.wrap_r};
  const int sizes[3] = {img.width, img.height, img.depth};
  for (int k = 0; k < c.dims; ++k) {
    const Wide u = wrapped_u(wraps[k], c.c[k], sizes[k]);
    Wide i = floor_div_pow2(u, kFix);
    if (u == Wide{sizes[k]} * kFixOne) i = sizes[k] - 1;
    idx[k] = wrap_index(wraps[k], i, sizes[k]);
  }
  Value v;
  add(v, 1.0, texel(img, s, idx));
  return v;
}

// LINEAR (§3.8.8, over 4 texels, or 8 in a 3D level) with u quantised to u_fx = round(256·u):
// i0 = ⌊u_fx/256 - 1/2⌋, α = frac(u_fx/256 - 1/2) (a multiple of 1/256), i1 = i0 + 1, REPEAT
// indices mod n; the same for t (β) and r (γ). A texel's weight is the product of its axes'.
Value linear(const TexImage& img, const SamplerState& s, const Coords& c) {
  int i[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  double alpha[3] = {0, 0, 0};
  const Wrap wraps[3] = {s.wrap_s, s.wrap_t, s.wrap_r};
  const int sizes[3] = {img.width, img.height, img.depth};
  for (int k = 0; k < c.dims; ++k) {
    const Wide u_fx = round_even_pow2(wrapped_u(wraps[k], c.c[k], sizes[k]), kFix - 8);
    const Wide x = u_fx - 128;
    const Wide i0 = floor_div_pow2(x, 8);
    alpha[k] = static_cast<double>(x - i0 * 256) / 256.0;
    i[k][0] = wrap_index(wraps[k], i0, sizes[k]);
    i[k][1] = wrap_index(wraps[k], i0 + 1, sizes[k]);
  }
  Value v;
  for (int corner = 0; corner < (1 << c.dims); ++corner) {
    double weight = 1.0;
    int idx[3] = {0, 0, 0};
    for (int k = 0; k < c.dims; ++k) {
      const int hi = (corner >> k) & 1;
      weight *= hi ? alpha[k] : 1.0 - alpha[k];
      idx[k] = i[k][hi];
    }
    add(v, weight, texel(img, s, idx));
  }
  return v;
}

Value filter_level(const TexImage& img, const SamplerState& s, bool lin, const Coords& c) {
  return lin ? linear(img, s, c) : nearest(img, s, c);
}

Rgba8 round_value(const Value& v) {
  auto r = [](double x) { return static_cast<std::uint8_t>(std::nearbyint(x)); };  // ties to even
  return {r(v.c[0]), r(v.c[1]), r(v.c[2]), r(v.c[3])};
}

// round(256·x) ties to even after clamping x to ±limit; NaN as 0 (the declared parameter
// quantisation).
std::int32_t param_fx(float v, double limit) {
  double x = std::isnan(v) ? 0.0 : v;
  if (x < -limit) x = -limit;
  if (x > limit) x = limit;
  return static_cast<std::int32_t>(std::nearbyint(x * 256.0));
}


// ---- depth textures (§3.8.13-§3.8.14) -------------------------------------------------------

// The texels and exact weights of one 2D lookup: NEAREST one texel of weight 1, LINEAR the four
// of §3.8.8 with weights (1 − α or α)(1 − β or β) (multiples of 2^-16, exact in double).
struct Tap {
  int idx[3] = {0, 0, 0};
  double weight = 0;
};

std::vector<Tap> footprint(const TexImage& img, const SamplerState& s, const Coords& c, bool lin) {
  const Wrap wraps[2] = {s.wrap_s, s.wrap_t};
  const int sizes[2] = {img.width, img.height};
  std::vector<Tap> taps;
  if (!lin) {
    Tap t;
    for (int k = 0; k < 2; ++k) {
      const Wide u = wrapped_u(wraps[k], c.c[k], sizes[k]);
      Wide i = floor_div_pow2(u, kFix);
      if (u == Wide{sizes[k]} * kFixOne) i = sizes[k] - 1;
      t.idx[k] = wrap_index(wraps[k], i, sizes[k]);
    }
    t.weight = 1.0;
    taps.push_back(t);
    return taps;
  }
  int i[2][2];
  double alpha[2];
  for (int k = 0; k < 2; ++k) {
    const Wide u_fx = round_even_pow2(wrapped_u(wraps[k], c.c[k], sizes[k]), kFix - 8);
    const Wide x = u_fx - 128;
    const Wide i0 = floor_div_pow2(x, 8);
    alpha[k] = static_cast<double>(x - i0 * 256) / 256.0;
    i[k][0] = wrap_index(wraps[k], i0, sizes[k]);
    i[k][1] = wrap_index(wraps[k], i0 + 1, sizes[k]);
  }
  for (int corner = 0; corner < 4; ++corner) {
    Tap t;
    t.weight = 1.0;
    for (int k = 0; k < 2; ++k) {
      const int hi = (corner >> k) & 1;
      t.weight *= hi ? alpha[k] : 1.0 - alpha[k];
      t.idx[k] = i[k][hi];
    }
    taps.push_back(t);
  }
  return taps;
}

// D_t of a texel, the border's depth outside the level. With a border (texel(), as for colours):
// every value from the bordered image, index −1..size on the bordered axes, the border's depth
// beyond.
std::uint32_t depth_texel(const TexImage& img, const SamplerState& s, const int (&ijk)[3]) {
  if (img.border_axes == 0) {
    if (ijk[0] < 0 || ijk[1] < 0 || ijk[0] >= img.width || ijk[1] >= img.height) return s.border_depth;
    return img.depth_texels[static_cast<std::size_t>(ijk[1]) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(ijk[0])];
  }
  if (ijk[0] < -1 || ijk[0] > img.width) return s.border_depth;
  long long offset = ijk[0] + 1;
  if (img.border_axes >= 2) {
    if (ijk[1] < -1 || ijk[1] > img.height) return s.border_depth;
    offset += static_cast<long long>(ijk[1] + 1) * (img.width + 2);
  }
  return img.bordered_depth[static_cast<std::size_t>(offset)];
}

// D_r = round(r·(2^32 − 1)) for r in [0, 1], ties to even, exactly: r·2^64 is an integer for
// r >= 2^-40 (a float's 24 significant bits), so D_r = round(r·2^64·(2^32 − 1) / 2^64) in 128
// bits. A positive r below 2^-40 gives r·(2^32 − 1) < 2^-8, so D_r = 0.
Wide depth_reference(float r) {
  if (r < 0x1p-40f) return 0;
  const Wide rfix = static_cast<Wide>(std::ldexp(static_cast<double>(r), 64));  // an integer: r's last bit is >= 2^-63
  return round_even_pow2(rfix * Wide{0xFFFFFFFFu}, 64);
}

// Table 3.24 (§3.8.14): the result is 1 when r FUNC D_t holds, r and D_t compared in depth units.
bool compare_holds(CompareFunc f, float r, std::uint32_t d) {
  const Wide dr = depth_reference(r), dt = d;
  switch (f) {
    case CompareFunc::Lequal: return dr <= dt;
    case CompareFunc::Gequal: return dr >= dt;
    case CompareFunc::Less: return dr < dt;
    case CompareFunc::Greater: return dr > dt;
    case CompareFunc::Equal: return dr == dt;
    case CompareFunc::Notequal: return dr != dt;
    case CompareFunc::Always: return true;
    case CompareFunc::Never: return false;
  }
  return false;
}

// One level's filtered value as an exact integer over 2^16: Σ (2^16·w)·v, v = D_t (depth units)
// or, comparing, 1 or 0.
Wide depth_level_sum(const TexImage& img, const SamplerState& s, const Coords& c, bool lin, float r) {
  Wide sum = 0;
  for (const Tap& t : footprint(img, s, c, lin)) {
    const std::uint32_t d = depth_texel(img, s, t.idx);
    const Wide v = s.compare ? Wide{compare_holds(s.compare_func, r, d) ? 1 : 0} : Wide{d};
    sum += static_cast<Wide>(t.weight * 65536.0) * v;
  }
  return sum;
}

// round(num / den) for num, den > 0, ties to even.
Wide round_div(Wide num, Wide den) {
  Wide q = num / den;
  const Wide r = num - q * den;
  if (2 * r > den || (2 * r == den && (q & 1) != 0)) q += 1;
  return q;
}

Rgba8 depth_result(const SamplerState& s, Wide sum24) {
  // sum24 is the filtered value times 2^24: of 0/1 results, or of depth units k / (2^32 − 1).
  const Wide den = s.compare ? (Wide{1} << 24) : (Wide{1} << 24) * Wide{0xFFFFFFFFu};
  const auto v = static_cast<std::uint8_t>(round_div(sum24 * 255, den));
  switch (s.depth_mode) {
    case DepthMode::Luminance: return {v, v, v, 255};
    case DepthMode::Intensity: return {v, v, v, v};
    case DepthMode::Alpha: return {0, 0, 0, v};
  }
  return {};
}

}  // namespace

std::int32_t texture_lambda_fx(double dsdx, double dtdx, double dsdy, double dtdy, int width, int height) {
  return texture_lambda_fx_3d({dsdx, dtdx, 0.0}, {dsdy, dtdy, 0.0}, width, height, 1);
}

std::int32_t texture_lambda_fx_3d(const std::array<double, 3>& dx, const std::array<double, 3>& dy, int width, int height, int depth) {
  auto z = [](double v) { return std::isnan(v) ? 0.0 : v; };
  const double ux = z(dx[0]) * width, vx = z(dx[1]) * height, wx = z(dx[2]) * depth;
  const double uy = z(dy[0]) * width, vy = z(dy[1]) * height, wy = z(dy[2]) * depth;
  const double rho = std::max(std::sqrt(ux * ux + vx * vx + wx * wx), std::sqrt(uy * uy + vy * vy + wy * wy));
  if (rho == 0) return -kLambdaInf;
  if (std::isinf(rho)) return kLambdaInf;
  return static_cast<std::int32_t>(std::nearbyint(256.0 * std::log2(rho)));
}

Rgba8 sample_texture(const Texture& tex, const SamplerState& s, const TexCoord& tc) {
  // Cube maps (§3.8.6, table 3.20): pick the face, then (s, t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2).
  int face = 0;
  float fs = tc.s, ft = tc.t;
  double dsdx = tc.dsdx, dtdx = tc.dtdx, dsdy = tc.dsdy, dtdy = tc.dtdy;
  if (tex.target() == TextureTarget::Texture1D) ft = 0.5f, dtdx = dtdy = 0.0;  // texture.h: a 1D texture
  if (tex.target() == TextureTarget::CubeMap) {
    auto fin = [](float v) { return std::isfinite(v) ? static_cast<double>(v) : 0.0; };
    auto nz = [](float v) { return std::isnan(v) ? 0.0 : static_cast<double>(v); };
    const double rx = fin(tc.s), ry = fin(tc.t), rz = fin(tc.r);
    const double rxx = nz(tc.dsdx), ryx = nz(tc.dtdx), rzx = nz(tc.drdx);
    const double rxy = nz(tc.dsdy), ryy = nz(tc.dtdy), rzy = nz(tc.drdy);
    // Major axis, llvmpipe's tie rule: z if |rz| >= max(|rx|, |ry|), else x if |rx| > |ry|, else y.
    double sc, tcc, ma, scx, scy, tcx, tcy, mx, my;  // values and x/y derivatives
    if (std::fabs(rz) >= std::max(std::fabs(rx), std::fabs(ry))) {
      if (rz >= 0) {  // +Z: sc = +rx, tc = -ry, ma = rz
        face = 4, sc = rx, tcc = -ry, ma = rz, scx = rxx, scy = rxy, tcx = -ryx, tcy = -ryy, mx = rzx, my = rzy;
      } else {  // -Z: sc = -rx, tc = -ry
        face = 5, sc = -rx, tcc = -ry, ma = rz, scx = -rxx, scy = -rxy, tcx = -ryx, tcy = -ryy, mx = rzx, my = rzy;
      }
    } else if (std::fabs(rx) > std::fabs(ry)) {
      if (rx >= 0) {  // +X: sc = -rz, tc = -ry, ma = rx
        face = 0, sc = -rz, tcc = -ry, ma = rx, scx = -rzx, scy = -rzy, tcx = -ryx, tcy = -ryy, mx = rxx, my = rxy;
      } else {  // -X: sc = +rz, tc = -ry
        face = 1, sc = rz, tcc = -ry, ma = rx, scx = rzx, scy = rzy, tcx = -ryx, tcy = -ryy, mx = rxx, my = rxy;
      }
    } else {
      if (ry >= 0) {  // +Y: sc = +rx, tc = +rz, ma = ry
        face = 2, sc = rx, tcc = rz, ma = ry, scx = rxx, scy = rxy, tcx = rzx, tcy = rzy, mx = ryx, my = ryy;
      } else {  // -Y: sc = +rx, tc = -rz
        face = 3, sc = rx, tcc = -rz, ma = ry, scx = rxx, scy = rxy, tcx = -rzx, tcy = -rzy, mx = ryx, my = ryy;
      }
    }
    const double m = std::fabs(ma);
    if (m == 0) {
      fs = ft = 0.5f;
      dsdx = dtdx = dsdy = dtdy = 0;
    } else {
      // d|ma| = sign(ma)·dma; quotient rule for s = (sc/|ma| + 1)/2.
      const double dmx = ma < 0 ? -mx : mx, dmy = ma < 0 ? -my : my;
      fs = static_cast<float>(0.5 * (sc / m + 1.0));
      ft = static_cast<float>(0.5 * (tcc / m + 1.0));
      dsdx = 0.5 * (scx * m - sc * dmx) / (m * m);
      dsdy = 0.5 * (scy * m - sc * dmy) / (m * m);
      dtdx = 0.5 * (tcx * m - tcc * dmx) / (m * m);
      dtdy = 0.5 * (tcy * m - tcc * dmy) / (m * m);
    }
  }

  const int base = s.base_level;
  const TexImage& b = tex.level(base, face);
  const bool three_d = tex.target() == TextureTarget::Texture3D;
  Coords cs;
  cs.c[0] = to_fixed(fs, s.wrap_s);
  cs.c[1] = to_fixed(ft, s.wrap_t);
  if (three_d) cs.c[2] = to_fixed(tc.r, s.wrap_r), cs.dims = 3;

  // λ (eq. 3.18): log2 ρ plus the clamped bias, then clamped to [MIN_LOD, MAX_LOD], in 1/256;
  // a 3D texture's ρ has the terms of w = depth·r too.
  std::int32_t lam = three_d ? texture_lambda_fx_3d({tc.dsdx, tc.dtdx, tc.drdx}, {tc.dsdy, tc.dtdy, tc.drdy}, b.width, b.height, b.depth)
                             : texture_lambda_fx(dsdx, dtdx, dsdy, dtdy, b.width, b.height);
  lam += param_fx(s.lod_bias, kMaxTextureLodBias);
  lam = std::min(std::max(lam, param_fx(s.min_lod, 65536.0)), param_fx(s.max_lod, 65536.0));
  const double lambda = lam / 256.0;

  // §3.8.9: magnification iff λ <= c; c = 0.5 for MAG LINEAR with a NEAREST_MIPMAP_* MIN filter.
  const bool c_half = s.mag_filter == Filter::Linear &&
                      (s.min_filter == Filter::NearestMipmapNearest || s.min_filter == Filter::NearestMipmapLinear);
  const double c = c_half ? 0.5 : 0.0;
  // A depth texture (§3.8.13): the same levels and weights, its values D_t or the 0/1 results
  // of comparing r with each D_t (§3.8.14), rounded to 8 bits at the end only.
  const float r01 = std::isnan(tc.r) ? 0.0f : std::min(std::max(tc.r, 0.0f), 1.0f);
  const auto depth_one = [&](const TexImage& img, bool l) { return depth_result(s, depth_level_sum(img, s, cs, l, r01) * 256); };
  if (tex.is_depth() && lambda <= c) return depth_one(b, s.mag_filter == Filter::Linear);
  if (lambda <= c) return round_value(filter_level(b, s, s.mag_filter == Filter::Linear, cs));

  // p = ⌊log2 max(w, h, d)⌋ + base, q = min(p, MAX_LEVEL) (§3.8.8; d = 1 but in 3D).
  int p = base;
  for (int size = std::max({b.width, b.height, b.depth}); size > 1; size /= 2) ++p;
  const int q = std::min(p, s.max_level);
  const bool lin = s.min_filter == Filter::Linear || s.min_filter == Filter::LinearMipmapNearest ||
                   s.min_filter == Filter::LinearMipmapLinear;
  switch (s.min_filter) {
    case Filter::Nearest:
    case Filter::Linear: return tex.is_depth() ? depth_one(b, lin) : round_value(filter_level(b, s, lin, cs));
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest: {
      // eq. 3.23
      int d;
      if (lambda <= 0.5) d = base;
      else if (base + lambda <= q + 0.5) d = static_cast<int>(std::ceil(base + lambda + 0.5)) - 1;
      else d = q;
      if (tex.is_depth()) return depth_one(tex.level(d, face), lin);
      return round_value(filter_level(tex.level(d, face), s, lin, cs));
    }
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear: {
      // eq. 3.24, 3.25: τ = (1 - frac λ)·τ1 + frac λ·τ2.
      int d1, d2;
      if (base + lambda >= q) {
        d1 = d2 = q;
      } else {
        d1 = static_cast<int>(std::floor(base + lambda));
        d2 = d1 + 1;
      }
      const double f = lambda - std::floor(lambda);
      if (tex.is_depth()) {
        const auto f256 = static_cast<Wide>(f * 256.0);  // λ is a multiple of 1/256
        return depth_result(s, (256 - f256) * depth_level_sum(tex.level(d1, face), s, cs, lin, r01) +
                                   f256 * depth_level_sum(tex.level(d2, face), s, cs, lin, r01));
      }
      const Value t1 = filter_level(tex.level(d1, face), s, lin, cs);
      const Value t2 = filter_level(tex.level(d2, face), s, lin, cs);
      Value v;
      for (int k = 0; k < 4; ++k) v.c[k] = (1.0 - f) * t1.c[k] + f * t2.c[k];
      return round_value(v);
    }
  }
  return {};
}

}  // namespace ffr::ref
