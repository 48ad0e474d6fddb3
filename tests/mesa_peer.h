// tests/mesa_peer.h — Mesa's llvmpipe, driven through OSMesa, as the real OpenGL that the
// differential tests and the benchmarks stand next to (docs/mesa-peer.md).
// In: the same Framebuffer size, VertexArrays, indices and DrawState that raster/draw.h takes.
// Out: llvmpipe's RGBA8 colour buffer, row 0 at window y = 0 like ffr::Framebuffer.
// The state is translated to GL 1.5 calls one to one; GL_DITHER is off for determinism.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "raster/accum.h"
#include "raster/draw.h"

namespace ffr::mesa {

// The environment recorded beside every comparison: which llvmpipe knobs were set.
std::string environment();

// Sets LP_NUM_THREADS (must be called before the first context is created to take effect).
void set_threads(int n);

class Context {
 public:
  // An RGBA8 OSMesa context with a 24-bit depth buffer and an 8-bit stencil buffer. Throws std::runtime_error when OSMesa
  // cannot create one.
  Context(int width, int height, int accum_bits = 0);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // The renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

  void clear(Rgba8 color, double depth = 1.0);
  // Draws independent triangles with the state; textures are uploaded (and cached by pointer
  // and contents for the lifetime of the context).
  void draw(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state);
  // Caches uploaded textures by address alone, for callers whose textures never change while
  // the context lives (the benchmarks: hashing every texel per draw would be charged to Mesa).
  void cache_textures_by_address(bool on);
  // Compiles each draw's calls into a display list first: 0 (the default) draws directly,
  // GL_COMPILE compiles then calls the list, GL_COMPILE_AND_EXECUTE draws while compiling.
  void use_display_lists(unsigned mode);
  // An occlusion query (GL_SAMPLES_PASSED) around the draws between the two calls; the second
  // returns its result.
  // glAccum (a context made with accumulation bits); glClearAccum and its clear.
  void accum(AccumOp op, float value);
  void clear_accum(std::array<float, 4> color);
  void begin_samples();
  std::uint64_t end_samples();
  // glFinish, then the colour buffer.
  std::span<const Rgba8> pixels();
  // The colour buffer copied into a Framebuffer's colour (depth untouched).
  void read(Framebuffer& fb);
  // glReadPixels of the stencil buffer (8 bits), row 0 at the bottom.
  std::vector<std::uint8_t> stencil();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void draw_calls(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state);
  void make_current() const;
  int width_, height_;
};

}  // namespace ffr::mesa
