// tests/fuzz/fuzz_obj_model.cpp — libFuzzer target for an OBJ with its MTL: the input is the OBJ
// text, then optionally a line "#MTL" and the MTL text -> parse_obj_model() (check_obj_text,
// tinyobjloader with the materials, smoothing groups, per-material parts, tangents), both with
// and without flat normals. Texture files are refused (no base folder: a warning). The
// contract: SceneError is fine; crashes, undefined behaviour, leaks, hangs and other exceptions
// are not. A model that loads is consistent: unit normals, indices in range.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "scenes/error.h"
#include "scenes/model.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_obj_model: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ffr;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string obj = text, mtl;
  if (const auto k = text.find("\n#MTL\n"); k != std::string::npos) {
    obj = text.substr(0, k + 1);
    mtl = text.substr(k + 6);
  }
  for (bool flat : {false, true}) {
    ModelOptions o;
    o.flat_normals = flat;
    o.max_file_bytes = 1 << 16;
    o.mesh.max_vertices = 4096;
    o.mesh.max_indices = 3 * 4096;
    Model m;
    try {
      m = parse_obj_model(obj, mtl, "fuzz.obj", "", o);
    } catch (const SceneError& e) {
      if (e.message.empty()) fail("a SceneError without a message");
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_obj_model: not a SceneError: %s\n", e.what());
      std::abort();
    }
    for (const ModelPart& p : m.parts) {
      const std::size_t n = p.mesh.positions.size();
      if (p.mesh.normals.size() != n || p.mesh.uvs.size() != n || p.mesh.indices.empty() || p.mesh.indices.size() % 3 != 0)
        fail("inconsistent part");
      for (std::uint32_t i : p.mesh.indices)
        if (i >= n) fail("index past the vertex count");
      for (const auto& v : p.mesh.normals)
        if (!(std::abs(v.x * v.x + v.y * v.y + v.z * v.z - 1.0f) < 1e-3f)) fail("a normal is not unit length");
    }
  }
  return 0;
}
