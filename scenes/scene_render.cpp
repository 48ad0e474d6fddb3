// scenes/scene_render.cpp — one code path renders every scene: the objects' techniques expand
// into passes, the scene's own passes follow, and the passes are one raster Frame (each pass a
// draw or a clear) into a cleared framebuffer. The pixel trace prints raster's per-fragment records with the pass they came from.
#include <algorithm>
#include <ostream>
#include <sstream>

#include "raster/frame.h"
#include "scenes/scene.h"
#include "scenes/technique.h"

namespace ffr {

std::vector<Pass> expand_passes(const Scene& scene, int width, int height, double time) {
  std::vector<Pass> out;
  for (const Object& o : scene.objects) {
    std::vector<Pass> p = expand_object(scene, o, width, height, time);
    for (Pass& x : p) out.push_back(std::move(x));
  }
  for (const Pass& p : scene.passes) out.push_back(p);
  return out;
}

namespace {

std::string indent(const std::string& text, const std::string& prefix) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out += prefix + line + "\n";
  return out;
}

}  // namespace

Framebuffer render_framebuffer(const Scene& scene, const RenderOptions& options, const SceneLimits& limits) {
  const int w = options.width > 0 ? options.width : scene.width;
  const int h = options.height > 0 ? options.height : scene.height;
  if (w > limits.max_framebuffer_side || h > limits.max_framebuffer_side ||
      static_cast<std::int64_t>(w) * h > limits.max_framebuffer_pixels)
    throw SceneError(scene.file, "", "framebuffer " + std::to_string(w) + "x" + std::to_string(h) +
                                         " is over the limits (side " + std::to_string(limits.max_framebuffer_side) + ", pixels " +
                                         std::to_string(limits.max_framebuffer_pixels) + "; raise them with --limit)");
  std::optional<std::array<int, 2>> window;
  if (options.trace) {
    const TracePixel t = *options.trace;
    if (t.x < 0 || t.y < 0 || t.x >= w || t.y >= h)
      throw SceneError(scene.file, "--trace-pixel",
                       "pixel " + std::to_string(t.x) + "," + std::to_string(t.y) + " is outside the " + std::to_string(w) + "x" +
                           std::to_string(h) + " image (0,0 is the top-left pixel)");
    window = std::array<int, 2>{t.x, h - 1 - t.y};
  }

  // The passes are counted object by object before any is kept: a scene of thousands of objects
  // is refused holding one object's passes at a time, not all of them.
  std::size_t total = scene.passes.size();
  for (const Object& o : scene.objects) total += expand_object(scene, o, w, h, options.time).size();
  if (static_cast<std::int64_t>(total) > limits.max_passes)
    throw SceneError(scene.file, "", "the scene expands to " + std::to_string(total) + " passes, more than the limit of " +
                                         std::to_string(limits.max_passes) + " (raise it with --limit passes=N)");
  const std::vector<Pass> passes = expand_passes(scene, w, h, options.time);

  Framebuffer fb(w, h);
  fb.clear_color(scene.clear_color);
  fb.clear_depth(scene.clear_depth);
  std::ostream* out = options.trace_out;
  if (window && out) {
    *out << "trace of pixel " << options.trace->x << "," << options.trace->y << " (image coordinates, 0,0 at the top left) = window "
         << (*window)[0] << "," << (*window)[1] << " (GL, y up) of a " << w << "x" << h << " framebuffer\n";
    *out << "cleared to " << to_string(scene.clear_color) << ", depth " << scene.clear_depth << "\n";
  }
  // All passes go into one frame, executed band by band at the end; a traced render runs each
  // pass as its own frame so that its records print with it (the same bytes either way).
  FrameOptions fo;
  fo.threads = options.threads;
  fo.trace_pixel = window;
  Frame frame(fb, fo);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const Pass& p = passes[i];
    if (p.clear) {
      const ClearPass& c = *p.clear;
      const PixelRect r = clear_rect(w, h, c.scissor);
      if (c.color) frame.clear_color(c.color_value, c.color_mask, r.x0, r.y0, r.x1, r.y1);
      if (c.depth) frame.clear_depth(c.depth_value, r.x0, r.y0, r.x1, r.y1);
      if (c.stencil) frame.clear_stencil(c.stencil_value, c.stencil_mask, r.x0, r.y0, r.x1, r.y1);
      if (window && out) *out << "\npass " << i << ": " << p.label << ": clear\n";
      continue;
    }
    std::vector<FragmentTrace> records;
    try {
      frame.draw(p.geometry->arrays, p.geometry->indices, p.state, window ? &records : nullptr);
    } catch (const std::invalid_argument& e) {
      // The loader validates everything draw() checks; reaching this is a loader bug, but the
      // message should still say which pass.
      throw std::runtime_error("pass " + p.label + ": " + e.what());
    }
    if (window) frame.flush();
    if (window && out) {
      *out << "\npass " << i << ": " << p.label << "\n";
      *out << "  state: " << to_string(p.state.fragment) << "\n";
      for (int u = 0; u < kMaxTextureUnits; ++u)
        if (p.state.fragment.units[u].enabled && !p.texture_names[u].empty())
          *out << "  unit " << u << " texture: " << p.texture_names[u] << "\n";
      if (records.empty()) *out << "  no fragment reached this pixel\n";
      for (std::size_t k = 0; k < records.size(); ++k) {
        *out << "  fragment " << (k + 1) << " of " << records.size() << ":\n";
        *out << indent(to_string(records[k]), "    ");
      }
    }
  }
  frame.flush();
  if (window && out) *out << "\nfinal pixel: " << to_string(fb.pixel((*window)[0], (*window)[1])) << "\n";
  return fb;
}

Image render(const Scene& scene, const RenderOptions& options, const SceneLimits& limits) {
  return image_from_framebuffer(render_framebuffer(scene, options, limits));
}

}  // namespace ffr
