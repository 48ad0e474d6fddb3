// tests/install/cxx/main.cpp — a C++ program using the installed ffraster (tests/install_test.sh):
// one triangle through draw() with a DrawState that blends ONE, ONE onto the clear colour, then
// the built-in default scene rendered through scenes/ and round-tripped through a PNG in memory
// (libpng), so every static library and its dependencies are linked and run.
#include <ffraster/ffraster.h>

#include <cstdint>
#include <cstdio>
#include <set>
#include <vector>

int main() {
  ffr::Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 64, 255});

  ffr::VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {3, -1, 0, 1}, {-1, 3, 0, 1}};  // covers the whole viewport
  const std::vector<std::uint32_t> indices{0, 1, 2};
  ffr::DrawState state;
  state.current_color = {1, 0, 0, 1};
  state.fragment.blend.enabled = true;
  state.fragment.blend.src_rgb = state.fragment.blend.dst_rgb = ffr::BlendFactor::One;
  state.fragment.blend.src_alpha = state.fragment.blend.dst_alpha = ffr::BlendFactor::One;
  ffr::draw(fb, v, indices, state);
  const ffr::Rgba8 p = fb.pixel(8, 8);
  if (p != ffr::Rgba8{255, 0, 64, 255}) {
    std::printf("draw: pixel (8, 8) is %d %d %d %d, expected 255 0 64 255\n", p.r, p.g, p.b, p.a);
    return 1;
  }

  ffr::RenderOptions options;
  options.width = options.height = 32;
  const ffr::Image image = ffr::render(ffr::default_scene(), options);
  const ffr::Image decoded = ffr::read_image_memory(ffr::encode_png(image), "memory.png");
  std::set<std::uint8_t> values(decoded.data.begin(), decoded.data.end());
  if (decoded.width != 32 || decoded.height != 32 || decoded.data != image.data || values.size() < 8) {
    std::printf("scenes: the default scene's 32x32 render did not survive a PNG round trip (%zu values)\n",
                values.size());
    return 1;
  }
  std::printf("ffraster C++ consumer: ok\n");
  return 0;
}
