// tests/fuzz/fuzz_raster.cpp — libFuzzer target for triangle setup and rasterization: random
// vertex data (positions with NaN, infinities, 1e30, w = 0, any sign) and random states into a
// small framebuffer. The contract: never undefined behaviour, never a hang, and the fast path
// equals the reference path byte for byte.
#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <vector>

#include "raster/draw.h"

namespace {

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  template <class T>
  T get() {
    T v{};
    if (n >= sizeof(T)) {
      std::memcpy(&v, p, sizeof(T));
      p += sizeof(T);
      n -= sizeof(T);
    } else {
      n = 0;
    }
    return v;
  }
  std::uint8_t byte() { return get<std::uint8_t>(); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ffr;
  Reader in{data, size};
  // 1..24 columns (one AVX-512 vector of 16 pixels and a tail; a span never reaches
  // kSpanChunk = 64 either way) and 1..40 rows (three bands of kBandRows = 16). Each draw costs
  // its bounding boxes' area twice (draw_reference tests every pixel of a box), so 48 x 48 ran
  // at 2400 exec/s and this at 4500 (20 s runs under ASan + UBSan from the same corpus).
  const int w = 1 + in.byte() % 24, h = 1 + in.byte() % 40;
  const std::uint8_t flags = in.byte();
  DrawState s;
  s.shade_model = (flags & 1) ? ShadeModel::Flat : ShadeModel::Smooth;
  s.cull.enabled = (flags & 2) != 0;
  s.cull.mode = static_cast<CullFace>((flags >> 2) % 3);
  s.cull.front = (flags & 16) ? FrontFace::Cw : FrontFace::Ccw;
  s.depth.test = (flags & 32) != 0;
  const std::uint8_t depth_byte = in.byte();
  s.depth.func = static_cast<CompareFunc>(depth_byte % 8);
  s.polygon_smooth = (depth_byte & 8) != 0;  // antialiased triangles (raster/smooth.h)
  s.fragment.blend.enabled = (flags & 64) != 0;
  s.fragment.blend.src_rgb = s.fragment.blend.src_alpha = static_cast<BlendFactor>(in.byte() % 15);
  s.fragment.blend.dst_rgb = s.fragment.blend.dst_alpha = static_cast<BlendFactor>(in.byte() % 14);
  s.fragment.blend.equation_rgb = s.fragment.blend.equation_alpha = static_cast<BlendEquation>(in.byte() % 5);
  if (flags & 128) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) s.projection[c][r] = in.get<float>();
  }
  const int nverts = in.byte() % 12 + 3;
  VertexArrays v;
  for (int i = 0; i < nverts; ++i) {
    glm::vec4 p;
    for (int k = 0; k < 4; ++k) p[k] = in.get<float>();
    v.positions.push_back(p);
    v.colors.push_back({in.byte() / 255.0f, in.byte() / 255.0f, in.byte() / 255.0f, in.byte() / 255.0f});
  }
  std::vector<std::uint32_t> idx;
  while (in.n > 0 && idx.size() < 64) idx.push_back(in.byte() % nverts);
  idx.resize(idx.size() / 3 * 3);

  Framebuffer fast(w, h), ref(w, h);
  fast.clear_color({1, 2, 3, 4});
  ref.clear_color({1, 2, 3, 4});
  fast.clear_depth(0.5);
  ref.clear_depth(0.5);
  DrawOptions serial;
  serial.threads = 1;  // no OpenMP team to start per execution; the bytes do not depend on it
  draw(fast, v, idx, s, serial);
  draw_reference(ref, v, idx, s);
  if (std::memcmp(fast.color().data(), ref.color().data(), fast.color().size_bytes()) != 0 ||
      std::memcmp(fast.depth().data(), ref.depth().data(), fast.depth().size_bytes()) != 0)
    std::abort();  // fast and reference paths disagree
  return 0;
}
