// scenes/model_gltf_schema.h — the located glTF 2.0 checks made before tinygltf reads a file
// (scenes/model_gltf_schema.cpp): types and ranges of the core properties, indices into the
// other arrays, node trees without cycles, glTF 1.0 and the required extensions.
// In: the file's JSON. Out: which extensions it uses, or SceneError(file, JSON pointer, message).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/error.h"

namespace ffr {

struct GltfSchemaResult {
  std::vector<std::string> used_supported;  // extensionsUsed that ffraster implements
  std::vector<std::string> used_ignored;    // extensionsUsed that it ignores (not required)
};

GltfSchemaResult check_gltf_schema(const std::string& file, const nlohmann::json& root);

}  // namespace ffr
