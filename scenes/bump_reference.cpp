// scenes/bump_reference.cpp — the per-pixel double-precision lighting reference (see the header).
//
// Coverage and attributes are obtained in two steps so that the first is exact and the second
// is in double:
//  1. Which triangle covers each pixel: the object's triangles, unshared (three vertices each),
//     are drawn through raster's own draw() with flat shading and triangle i's index in the
//     colour (bytes k/255, which convert back to k exactly), with the techniques' matrices,
//     viewport, culling and depth test. The coverage is therefore raster's, pixel for pixel —
//     the techniques' first pass covers the same pixels, and their later passes (LEQUAL on the
//     same depths) too.
//  2. At each covered pixel centre, the perspective-correct barycentrics of that triangle are
//     solved in double from its clip-space vertices (x, y, w): M c = (X_ndc, Y_ndc, 1) with
//     M's columns the vertices, b = c / (c0 + c1 + c2). This is homogeneous interpolation, so it
//     needs no division by w per vertex and is right for triangles that raster clipped.
// Everything after that (frames, light, bilinear height gradient, base texture) is double.
#include "scenes/bump_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenes/tangent.h"
#include "scenes/technique.h"

namespace ffr {

namespace {

using glm::dvec3;

// Texel index i of a level `size` wide under `wrap` (REPEAT or CLAMP_TO_EDGE, §3.8.7).
int wrap_index(int i, int size, Wrap wrap) {
  if (wrap == Wrap::Repeat) return ((i % size) + size) % size;
  return std::clamp(i, 0, size - 1);
}

void check_wrap(const SamplerState& s, const std::string& what) {
  for (Wrap w : {s.wrap_s, s.wrap_t})
    if (w != Wrap::Repeat && w != Wrap::ClampToEdge)
      throw std::invalid_argument("bump_reference: the " + what + " texture must wrap with repeat or clamp_to_edge");
}

const TextureDef& texture_2d(const Scene& scene, const std::string& name, const std::string& role) {
  const auto it = scene.textures.find(name);
  if (it == scene.textures.end()) throw std::invalid_argument("bump_reference: no " + role + " texture \"" + name + "\"");
  if (it->second.texture->target() != TextureTarget::Texture2D)
    throw std::invalid_argument("bump_reference: the " + role + " texture \"" + name + "\" is not 2D");
  check_wrap(it->second.sampler, role);
  return it->second;
}

// The four texels around (s, t) and the fractions, GL's LINEAR on one level.
struct Footprint {
  int x0, x1, y0, y1;
  double a, b;  // fractions along s and t
};

Footprint footprint(const TexImage& level, const SamplerState& sampler, double s, double t) {
  // Far-off coordinates are clamped before the conversion to int (which they would overflow);
  // at 2^30 texels a double has no fraction left to filter with anyway.
  constexpr double kFar = 1 << 30;
  const double u = std::clamp(s * level.width - 0.5, -kFar, kFar), v = std::clamp(t * level.height - 0.5, -kFar, kFar);
  const double fu = std::floor(u), fv = std::floor(v);
  const int i = static_cast<int>(fu), j = static_cast<int>(fv);
  return {wrap_index(i, level.width, sampler.wrap_s), wrap_index(i + 1, level.width, sampler.wrap_s),
          wrap_index(j, level.height, sampler.wrap_t), wrap_index(j + 1, level.height, sampler.wrap_t), u - fu, v - fv};
}

dvec3 bilinear_rgb(const TexImage& level, const SamplerState& sampler, double s, double t) {
  const Footprint f = footprint(level, sampler, s, t);
  auto texel = [&](int x, int y) {
    const Rgba8 c = level.at(x, y);
    return dvec3(c.r, c.g, c.b) / 255.0;
  };
  return (1 - f.a) * (1 - f.b) * texel(f.x0, f.y0) + f.a * (1 - f.b) * texel(f.x1, f.y0) + (1 - f.a) * f.b * texel(f.x0, f.y1) +
         f.a * f.b * texel(f.x1, f.y1);
}

// Triangle index -> colour bytes (k/255 converts back to the byte k exactly), alpha 255 = covered.
glm::vec4 id_color(std::size_t id) {
  auto byte = [](std::size_t v) { return static_cast<float>(v & 0xFF) / 255.0f; };
  return {byte(id), byte(id >> 8), byte(id >> 16), 1.0f};
}

// The per-vertex data of the mesh the techniques draw: tangents computed if the loader did not.
const Mesh& mesh_with_tangents(const MeshDef& def, Mesh& storage) {
  if (!def.mesh.tangents.empty() || def.mesh.uvs.empty()) return def.mesh;
  storage = def.mesh;
  compute_tangents(storage);
  return storage;
}

}  // namespace

HeightSample bilinear_height(const TexImage& level, const SamplerState& sampler, double s, double t) {
  const Footprint f = footprint(level, sampler, s, t);
  const double h00 = level.at(f.x0, f.y0).r / 255.0, h10 = level.at(f.x1, f.y0).r / 255.0;
  const double h01 = level.at(f.x0, f.y1).r / 255.0, h11 = level.at(f.x1, f.y1).r / 255.0;
  HeightSample out;
  out.h = (1 - f.a) * (1 - f.b) * h00 + f.a * (1 - f.b) * h10 + (1 - f.a) * f.b * h01 + f.a * f.b * h11;
  out.dh_du = (1 - f.b) * (h10 - h00) + f.b * (h11 - h01);
  out.dh_dv = (1 - f.a) * (h01 - h00) + f.a * (h11 - h10);
  return out;
}

std::vector<std::int64_t> triangle_ids(const Scene& scene, const Object& object, int width, int height, double time) {
  const Mesh& m = scene.meshes.at(object.mesh).mesh;
  const std::size_t tris = m.triangle_count();
  if (tris >= (std::size_t{1} << 24)) throw std::invalid_argument("triangle_ids: more than 2^24 - 1 triangles");
  VertexArrays v;
  v.positions.reserve(3 * tris);
  v.colors.reserve(3 * tris);
  std::vector<std::uint32_t> indices(3 * tris);
  for (std::size_t i = 0; i < 3 * tris; ++i) {
    v.positions.emplace_back(m.positions[m.indices[i]], 1.0f);
    v.colors.push_back(id_color(i / 3));
    indices[i] = static_cast<std::uint32_t>(i);
  }
  // The state every technique pass shares (technique.cpp's base_state), flat shaded, untextured.
  DrawState s;
  s.viewport = region_viewport(object, width, height);
  s.modelview = view_matrix(scene.camera) * model_at(object, time);
  s.projection = projection_matrix(scene.camera, s.viewport.width, s.viewport.height);
  s.depth.test = true;
  s.depth.func = CompareFunc::Lequal;
  s.cull.enabled = object.cull;
  s.cull.mode = CullFace::Back;
  s.shade_model = ShadeModel::Flat;
  Framebuffer fb(width, height);  // colour (0, 0, 0, 0): alpha 0 = not covered
  fb.clear_depth(scene.clear_depth);
  draw(fb, v, indices, s);

  std::vector<std::int64_t> ids(static_cast<std::size_t>(width) * height, -1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Rgba8 p = fb.pixel(x, height - 1 - y);
      if (p.a == 0) continue;
      const std::int64_t id = p.r | (p.g << 8) | (p.b << 16);
      if (static_cast<std::size_t>(id) >= tris) throw std::logic_error("triangle_ids: a colour decoded to no triangle");
      ids[static_cast<std::size_t>(y) * width + x] = id;
    }
  return ids;
}

ReferenceImage bump_reference(const Scene& scene, const Object& object, const BumpReferenceParams& params, int width, int height) {
  const MeshDef& def = scene.meshes.at(object.mesh);
  if (def.mesh.uvs.empty()) throw std::invalid_argument("bump_reference: the mesh has no texture coordinates");
  Mesh storage;
  const Mesh& m = mesh_with_tangents(def, storage);
  const TextureDef& base = texture_2d(scene, object.base, "base");
  const TextureDef& hgt = texture_2d(scene, params.height, "height");
  const TexImage& base0 = base.texture->level(0);
  const TexImage& height0 = hgt.texture->level(0);

  const std::vector<std::int64_t> ids = triangle_ids(scene, object, width, height, params.time);

  const glm::dmat4 model(model_at(object, params.time));
  const Viewport vp = region_viewport(object, width, height);
  const glm::dmat4 mvp = glm::dmat4(projection_matrix(scene.camera, vp.width, vp.height)) * glm::dmat4(view_matrix(scene.camera)) * model;
  const glm::dmat4 inverse = glm::inverse(model);
  const Light light = light_at(scene, params.time);
  const glm::dvec4 lh = inverse * glm::dvec4(glm::dvec3(light.directional ? light.direction : light.position), light.directional ? 0.0 : 1.0);
  const dvec3 light_obj = light.directional ? dvec3(lh) : dvec3(lh) / lh.w;
  const dvec3 color(object.color);
  const glm::dvec2 uv_scale(object.uv_scale);

  ReferenceImage out;
  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<std::size_t>(width) * height, dvec3(0.0));
  out.covered.assign(out.rgb.size(), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::int64_t id = ids[out.index(x, y)];
      if (id < 0) continue;
      const std::uint32_t* tri = &m.indices[3 * static_cast<std::size_t>(id)];
      // Pixel centre in NDC; GL window y runs up, file rows down.
      const double X = 2.0 * (x + 0.5 - vp.x) / vp.width - 1.0;
      const double Y = 2.0 * ((height - 1 - y) + 0.5 - vp.y) / vp.height - 1.0;
      glm::dmat3 M;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec4 c = mvp * glm::dvec4(glm::dvec3(m.positions[tri[k]]), 1.0);
        M[k] = dvec3(c.x, c.y, c.w);
      }
      const dvec3 c = glm::inverse(M) * dvec3(X, Y, 1.0);
      const dvec3 b = c / (c.x + c.y + c.z);
      // A triangle seen exactly edge-on can cover a pixel in raster's fixed point and still be
      // singular here; such a pixel is left out rather than poisoning the sums with NaN.
      if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.z)) continue;
      auto lerp3 = [&](auto get) { return b.x * get(tri[0]) + b.y * get(tri[1]) + b.z * get(tri[2]); };
      const dvec3 P = lerp3([&](std::uint32_t i) { return dvec3(m.positions[i]); });
      const glm::dvec2 uv = lerp3([&](std::uint32_t i) { return glm::dvec2(m.uvs[i]) * uv_scale; });
      const dvec3 Ti = lerp3([&](std::uint32_t i) { return dvec3(glm::vec3(m.tangents[i])); });
      const dvec3 Bi = lerp3([&](std::uint32_t i) { return dvec3(m.bitangents[i]); });
      const dvec3 N = glm::normalize(lerp3([&](std::uint32_t i) { return dvec3(m.normals[i]); }));
      // Re-orthonormalised frame: T by Gram-Schmidt against N, B = ±(N x T) on the side of the
      // interpolated B (a mirrored mapping keeps its handedness).
      const dvec3 T = glm::normalize(Ti - N * glm::dot(N, Ti));
      const dvec3 NxT = glm::cross(N, T);
      const dvec3 B = glm::dot(NxT, Bi) < 0 ? -NxT : NxT;
      const dvec3 L = glm::normalize(light.directional ? light_obj : light_obj - P);
      const dvec3 l(glm::dot(L, T), glm::dot(L, B), glm::dot(L, N));

      const HeightSample hs = bilinear_height(height0, hgt.sampler, uv.x, uv.y);
      const dvec3 n = glm::normalize(dvec3(-params.strength * hs.dh_du, -params.strength * hs.dh_dv, 1.0));
      const double diffuse = std::max(0.0, glm::dot(n, l));
      out.rgb[out.index(x, y)] = bilinear_rgb(base0, base.sampler, uv.x, uv.y) * color * diffuse;
      out.covered[out.index(x, y)] = 1;
    }
  }
  return out;
}

}  // namespace ffr
