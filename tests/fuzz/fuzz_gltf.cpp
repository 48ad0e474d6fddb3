// tests/fuzz/fuzz_gltf.cpp — libFuzzer target for glTF 2.0 files in memory: bytes -> parse_gltf()
// (the GLB container, the strict JSON, the located schema checks, tinygltf's parser with
// ffraster's image hook, the bounds-checked accessor reads, the node walk, image decoding through
// image_io.h) -> merged_mesh(). JSON text and GLB are both tried: the first bytes decide. External
// files are refused (no base folder). The contract: SceneError is fine; crashes, undefined
// behaviour, leaks, hangs and other exceptions are not. A model that loads is consistent.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "scenes/error.h"
#include "scenes/model.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_gltf: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ffr;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  ModelOptions o;
  o.max_file_bytes = 1 << 20;
  o.mesh.max_vertices = 1 << 14;
  o.mesh.max_indices = 3 << 14;
  o.images = ImageLimits(512, 512);
  o.images.max_pixels = 1 << 16;
  Model m;
  try {
    m = parse_gltf(bytes, "fuzz.gltf", "", o);
  } catch (const SceneError& e) {
    if (e.message.empty()) fail("a SceneError without a message");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_gltf: not a SceneError: %s\n", e.what());
    std::abort();
  }
  if (m.parts.empty()) fail("a model without parts loaded");
  for (const ModelPart& p : m.parts) {
    const std::size_t n = p.mesh.positions.size();
    if (p.mesh.normals.size() != n || p.mesh.indices.empty() || p.mesh.indices.size() % 3 != 0) fail("inconsistent part");
    if (p.has_uvs && p.mesh.uvs.size() != n) fail("uvs missing");
    if (p.has_tangents && (p.mesh.tangents.size() != n || p.mesh.bitangents.size() != n)) fail("tangents missing");
    for (std::uint32_t i : p.mesh.indices)
      if (i >= n) fail("index past the vertex count");
    if (p.material >= static_cast<int>(m.materials.size())) fail("material out of range");
  }
  for (const ModelMaterial& mat : m.materials)
    for (int i : {mat.base.image, mat.normal.image, mat.height.image})
      if (i >= static_cast<int>(m.images.size())) fail("image out of range");
  (void)merged_mesh(m);
  return 0;
}
