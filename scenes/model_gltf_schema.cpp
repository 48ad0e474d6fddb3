// scenes/model_gltf_schema.cpp — the glTF 2.0 schema checks ffraster makes before tinygltf reads
// a file: the type and range of every core property it or tinygltf reads, every index into
// another array, glTF 1.0 and the required extensions. Each failure is a SceneError located by
// the JSON pointer of the offending value, so that a broken file gets one message naming the
// place (tinygltf's own messages name no place, and it accepts some wrong types silently).
#include "scenes/model_gltf_schema.h"

#include <algorithm>
#include <set>

#include "scenes/scene_json.h"

namespace ffr {

namespace {

using sj::Json;
using sj::Node;

// The extensions ffraster implements, so that a file may require them.
constexpr std::string_view kSupportedRequired[] = {"KHR_texture_transform", "KHR_mesh_quantization"};

struct Counts {
  std::size_t accessors = 0, buffer_views = 0, buffers = 0, meshes = 0, nodes = 0, materials = 0, textures = 0, images = 0,
              samplers = 0, cameras = 0, skins = 0, scenes = 0;
};

class Checker {
 public:
  Checker(const std::string& file, const Json& root) : file_(file), root_(file, root) {}

  GltfSchemaResult run() {
    if (!root_.is_object()) root_.fail("a glTF file is a JSON object, got " + root_.describe());
    asset();
    extensions_lists();
    counts_.accessors = array_size("accessors");
    counts_.buffer_views = array_size("bufferViews");
    counts_.buffers = array_size("buffers");
    counts_.meshes = array_size("meshes");
    counts_.nodes = array_size("nodes");
    counts_.materials = array_size("materials");
    counts_.textures = array_size("textures");
    counts_.images = array_size("images");
    counts_.samplers = array_size("samplers");
    counts_.cameras = array_size("cameras");
    counts_.skins = array_size("skins");
    counts_.scenes = array_size("scenes");
    array_size("animations");
    if (auto v = root_.find("scene")) index(*v, counts_.scenes, "scene");
    each("scenes", [&](const Node& s) {
      if (auto v = s.find("nodes")) unique_indices(*v, counts_.nodes, "node");
      optional_string(s, "name");
    });
    each("nodes", [&](const Node& n) { node(n); });
    each("meshes", [&](const Node& m) { mesh(m); });
    each("accessors", [&](const Node& a) { accessor(a); });
    each("bufferViews", [&](const Node& b) { buffer_view(b); });
    each("buffers", [&](const Node& b) {
      optional_string(b, "uri");
      optional_string(b, "name");
      b.at("byteLength").integer(1, std::int64_t{1} << 53);
    });
    each("materials", [&](const Node& m) { material(m); });
    each("textures", [&](const Node& t) {
      if (auto v = t.find("sampler")) index(*v, counts_.samplers, "sampler");
      if (auto v = t.find("source")) index(*v, counts_.images, "image");
      optional_string(t, "name");
      optional_object(t, "extensions");
    });
    each("images", [&](const Node& i) { image(i); });
    each("samplers", [&](const Node& s) {
      if (auto v = s.find("magFilter")) one_of(*v, {9728, 9729}, "magFilter (NEAREST 9728, LINEAR 9729)");
      if (auto v = s.find("minFilter")) one_of(*v, {9728, 9729, 9984, 9985, 9986, 9987}, "minFilter (9728, 9729, 9984..9987)");
      for (const char* k : {"wrapS", "wrapT"})
        if (auto v = s.find(k)) one_of(*v, {33071, 33648, 10497}, std::string(k) + " (CLAMP_TO_EDGE 33071, MIRRORED_REPEAT 33648, REPEAT 10497)");
      optional_string(s, "name");
    });
    each("cameras", [&](const Node& c) { camera(c); });
    each("skins", [&](const Node& s) {
      unique_indices(s.at("joints"), counts_.nodes, "node");
      if (auto v = s.find("inverseBindMatrices")) index(*v, counts_.accessors, "accessor");
      if (auto v = s.find("skeleton")) index(*v, counts_.nodes, "node");
    });
    each("animations", [&](const Node& a) {
      if (!a.is_object()) a.fail("expected an animation object, got " + a.describe());
    });
    node_graph();
    return result_;
  }

 private:
  void asset() {
    const auto a = root_.find("asset");
    if (!a) {
      // glTF 1.0 files without an asset are still 1.0 when they have its object-shaped arrays.
      if (root_.has("meshes") && root_.json()["meshes"].is_object()) throw SceneError(file_, "/asset", "glTF 1.0 is not supported");
      root_.fail("has no \"asset\" (required: {\"version\": \"2.0\"})");
    }
    if (!a->is_object()) a->fail("expected an object, got " + a->describe());
    const Node v = a->at("version");
    if (!v.is_string()) {
      if (v.is_number() && v.json().get<double>() < 2.0) throw SceneError(file_, v.where(), "glTF 1.0 is not supported");
      v.fail("expected a version string such as \"2.0\", got " + v.describe());
    }
    const std::string& s = v.string();
    if (s.starts_with("1.") || s == "1" || s.starts_with("0.")) throw SceneError(file_, v.where(), "glTF 1.0 is not supported");
    if (!s.starts_with("2.")) v.fail("glTF version \"" + s + "\" is not supported (ffraster reads glTF 2.x)");
    if (auto m = a->find("minVersion")) {
      const std::string& mv = m->string();
      if (mv != "2.0") m->fail("minVersion \"" + mv + "\" is newer than the glTF 2.0 ffraster reads");
    }
  }

  void extensions_lists() {
    std::set<std::string> used;
    if (auto u = root_.find("extensionsUsed")) {
      const std::size_t n = u->expect_array(0, SIZE_MAX, "an array of extension names");
      for (std::size_t i = 0; i < n; ++i) used.insert((*u)[i].string());
    }
    if (auto r = root_.find("extensionsRequired")) {
      const std::size_t n = r->expect_array(0, SIZE_MAX, "an array of extension names");
      for (std::size_t i = 0; i < n; ++i) {
        const std::string& e = (*r)[i].string();
        if (std::find(std::begin(kSupportedRequired), std::end(kSupportedRequired), e) == std::end(kSupportedRequired))
          (*r)[i].fail("the file requires extension " + e + ", which ffraster does not implement (it implements " +
                       sj::join_or(kSupportedRequired) + ")");
      }
    }
    for (const std::string& e : used)
      if (e == "KHR_texture_transform" || e == "KHR_mesh_quantization")
        result_.used_supported.push_back(e);
      else
        result_.used_ignored.push_back(e);
  }

  std::size_t array_size(const char* key) {
    if (auto v = root_.find(key)) return v->expect_array(0, SIZE_MAX, std::string("an array of ") + key);
    return 0;
  }

  template <class F>
  void each(const char* key, F&& f) {
    if (auto v = root_.find(key)) {
      for (std::size_t i = 0; i < v->size(); ++i) {
        const Node e = (*v)[i];
        if (!e.is_object()) e.fail("expected an object, got " + e.describe());
        f(e);
      }
    }
  }

  void index(const Node& v, std::size_t count, std::string_view what) {
    if (!v.is_number()) v.fail("expected the index of a " + std::string(what) + ", got " + v.describe());
    const std::int64_t i = v.integer(0, std::int64_t{1} << 31);
    if (static_cast<std::size_t>(i) >= count)
      v.fail(std::string(what) + " " + std::to_string(i) + " does not exist (" +
             (count == 0 ? std::string("there are none") : "there are " + std::to_string(count) + ": 0.." + std::to_string(count - 1)) + ")");
  }

  void unique_indices(const Node& v, std::size_t count, std::string_view what) {
    const std::size_t n = v.expect_array(0, SIZE_MAX, "an array of " + std::string(what) + " indices");
    std::set<std::int64_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
      index(v[i], count, what);
      if (!seen.insert(v[i].integer(0, std::int64_t{1} << 31)).second) v[i].fail(std::string(what) + " listed twice");
    }
  }

  void one_of(const Node& v, std::initializer_list<std::int64_t> allowed, const std::string& what) {
    const std::int64_t x = v.integer(INT32_MIN, INT32_MAX);
    if (std::find(allowed.begin(), allowed.end(), x) == allowed.end()) v.fail("expected " + what + ", got " + std::to_string(x));
  }

  void optional_string(const Node& o, const char* key) {
    if (auto v = o.find(key)) v->string();
  }
  void optional_object(const Node& o, const char* key) {
    if (auto v = o.find(key); v && !v->is_object()) v->fail("expected an object, got " + v->describe());
  }
  void optional_count(const Node& o, const char* key, std::int64_t lo, std::int64_t hi) {
    if (auto v = o.find(key)) v->integer(lo, hi);
  }

  void node(const Node& n) {
    optional_string(n, "name");
    if (auto v = n.find("camera")) index(*v, counts_.cameras, "camera");
    if (auto v = n.find("mesh")) index(*v, counts_.meshes, "mesh");
    if (auto v = n.find("skin")) index(*v, counts_.skins, "skin");
    if (auto v = n.find("children")) unique_indices(*v, counts_.nodes, "node");
    if (auto v = n.find("matrix")) {
      v->numbers(16);
      if (n.has("translation") || n.has("rotation") || n.has("scale")) v->fail("a node has a matrix or translation/rotation/scale, not both");
    }
    if (auto v = n.find("translation")) v->numbers(3);
    if (auto v = n.find("rotation")) v->numbers(4, -1.0, 1.0);
    if (auto v = n.find("scale")) v->numbers(3);
    if (auto v = n.find("weights")) v->numbers_between(0, SIZE_MAX);
    optional_object(n, "extensions");
  }

  void mesh(const Node& m) {
    optional_string(m, "name");
    const Node p = m.at("primitives");
    const std::size_t n = p.expect_array(1, SIZE_MAX, "an array of primitives");
    for (std::size_t i = 0; i < n; ++i) {
      const Node q = p[i];
      if (!q.is_object()) q.fail("expected a primitive object, got " + q.describe());
      const Node a = q.at("attributes");
      if (!a.is_object()) a.fail("expected an object of attribute accessors, got " + a.describe());
      for (auto it = a.json().begin(); it != a.json().end(); ++it)
        index(Node(file_, it.value(), a.pointer() + "/" + sj::escape_token(it.key())), counts_.accessors, "accessor");
      if (auto v = q.find("indices")) index(*v, counts_.accessors, "accessor");
      if (auto v = q.find("material")) index(*v, counts_.materials, "material");
      if (auto v = q.find("mode")) v->integer(0, 6);
      if (auto v = q.find("targets")) {
        const std::size_t nt = v->expect_array(1, SIZE_MAX, "an array of morph targets");
        for (std::size_t t = 0; t < nt; ++t) {
          const Node target = (*v)[t];
          if (!target.is_object()) target.fail("expected a morph target object, got " + target.describe());
          for (auto it = target.json().begin(); it != target.json().end(); ++it)
            index(Node(file_, it.value(), target.pointer() + "/" + sj::escape_token(it.key())), counts_.accessors, "accessor");
        }
      }
      optional_object(q, "extensions");
    }
    if (auto v = m.find("weights")) v->numbers_between(0, SIZE_MAX);
  }

  void accessor(const Node& a) {
    optional_string(a, "name");
    if (auto v = a.find("bufferView")) index(*v, counts_.buffer_views, "bufferView");
    optional_count(a, "byteOffset", 0, std::int64_t{1} << 53);
    one_of(a.at("componentType"), {5120, 5121, 5122, 5123, 5125, 5126},
           "componentType BYTE 5120, UNSIGNED_BYTE 5121, SHORT 5122, UNSIGNED_SHORT 5123, UNSIGNED_INT 5125 or FLOAT 5126");
    if (auto v = a.find("normalized")) v->boolean();
    a.at("count").integer(1, std::int64_t{1} << 53);
    const Node t = a.at("type");
    static constexpr std::string_view kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    const std::string& ts = t.string();
    if (std::find(std::begin(kTypes), std::end(kTypes), ts) == std::end(kTypes))
      t.fail("unknown accessor type \"" + ts + "\"" + sj::did_you_mean(ts, kTypes) + " (expected " + sj::join_or(kTypes) + ")");
    if (auto v = a.find("max")) v->numbers_between(1, 16);
    if (auto v = a.find("min")) v->numbers_between(1, 16);
    if (auto s = a.find("sparse")) {
      if (!s->is_object()) s->fail("expected an object, got " + s->describe());
      s->at("count").integer(1, std::int64_t{1} << 53);
      const Node i = s->at("indices");
      if (!i.is_object()) i.fail("expected an object, got " + i.describe());
      index(i.at("bufferView"), counts_.buffer_views, "bufferView");
      optional_count(i, "byteOffset", 0, std::int64_t{1} << 53);
      one_of(i.at("componentType"), {5121, 5123, 5125}, "componentType UNSIGNED_BYTE 5121, UNSIGNED_SHORT 5123 or UNSIGNED_INT 5125");
      const Node v = s->at("values");
      if (!v.is_object()) v.fail("expected an object, got " + v.describe());
      index(v.at("bufferView"), counts_.buffer_views, "bufferView");
      optional_count(v, "byteOffset", 0, std::int64_t{1} << 53);
    }
  }

  void buffer_view(const Node& b) {
    optional_string(b, "name");
    index(b.at("buffer"), counts_.buffers, "buffer");
    optional_count(b, "byteOffset", 0, std::int64_t{1} << 53);
    b.at("byteLength").integer(1, std::int64_t{1} << 53);
    if (auto v = b.find("byteStride")) {
      const std::int64_t s = v->integer(4, 252);
      if (s % 4 != 0) v->fail("byteStride must be a multiple of 4, got " + std::to_string(s));
    }
    if (auto v = b.find("target")) one_of(*v, {34962, 34963}, "target ARRAY_BUFFER 34962 or ELEMENT_ARRAY_BUFFER 34963");
  }

  void texture_info(const Node& t, bool normal, bool occlusion) {
    if (!t.is_object()) t.fail("expected a texture info object ({\"index\": N}), got " + t.describe());
    index(t.at("index"), counts_.textures, "texture");
    optional_count(t, "texCoord", 0, 1 << 20);
    if (normal)
      if (auto v = t.find("scale")) v->number();
    if (occlusion)
      if (auto v = t.find("strength")) v->number(0, 1);
    if (auto e = t.find("extensions")) {
      if (!e->is_object()) e->fail("expected an object, got " + e->describe());
      if (auto x = e->find("KHR_texture_transform")) {
        if (!x->is_object()) x->fail("expected a KHR_texture_transform object, got " + x->describe());
        if (auto v = x->find("offset")) v->numbers(2);
        if (auto v = x->find("rotation")) v->number();
        if (auto v = x->find("scale")) v->numbers(2);
        optional_count(*x, "texCoord", 0, 1 << 20);
      }
    }
  }

  void material(const Node& m) {
    optional_string(m, "name");
    if (auto p = m.find("pbrMetallicRoughness")) {
      if (!p->is_object()) p->fail("expected an object, got " + p->describe());
      if (auto v = p->find("baseColorFactor")) v->numbers(4, 0.0, 1.0);
      if (auto v = p->find("baseColorTexture")) texture_info(*v, false, false);
      if (auto v = p->find("metallicFactor")) v->number(0.0, 1.0);
      if (auto v = p->find("roughnessFactor")) v->number(0.0, 1.0);
      if (auto v = p->find("metallicRoughnessTexture")) texture_info(*v, false, false);
    }
    if (auto v = m.find("normalTexture")) texture_info(*v, true, false);
    if (auto v = m.find("occlusionTexture")) texture_info(*v, false, true);
    if (auto v = m.find("emissiveTexture")) texture_info(*v, false, false);
    if (auto v = m.find("emissiveFactor")) v->numbers(3, 0.0, 1.0);
    if (auto v = m.find("alphaMode")) {
      const std::string& s = v->string();
      if (s != "OPAQUE" && s != "MASK" && s != "BLEND") v->fail("expected alphaMode OPAQUE, MASK or BLEND, got \"" + s + "\"");
    }
    if (auto v = m.find("alphaCutoff")) v->number(0.0);
    if (auto v = m.find("doubleSided")) v->boolean();
    optional_object(m, "extensions");
  }

  void image(const Node& i) {
    optional_string(i, "name");
    optional_string(i, "uri");
    optional_string(i, "mimeType");
    if (auto v = i.find("bufferView")) index(*v, counts_.buffer_views, "bufferView");
    if (i.has("uri") == i.has("bufferView")) i.fail("an image has exactly one of \"uri\" and \"bufferView\"");
    if (i.has("bufferView") && !i.has("mimeType")) i.fail("an image in a bufferView needs a \"mimeType\"");
  }

  void camera(const Node& c) {
    optional_string(c, "name");
    const std::string& type = c.at("type").string();
    if (type == "perspective") {
      const Node p = c.at("perspective");
      if (!p.is_object()) p.fail("expected an object, got " + p.describe());
      if (auto v = p.find("aspectRatio")) v->number(1e-30);
      p.at("yfov").number(1e-30, 3.14159265);
      p.at("znear").number(1e-30);
      if (auto v = p.find("zfar")) v->number(1e-30);
    } else if (type == "orthographic") {
      const Node o = c.at("orthographic");
      if (!o.is_object()) o.fail("expected an object, got " + o.describe());
      o.at("xmag").number();
      o.at("ymag").number();
      o.at("znear").number(0.0);
      o.at("zfar").number(1e-30);
    } else {
      c.at("type").fail("expected camera type \"perspective\" or \"orthographic\", got \"" + type + "\"");
    }
  }

  // Every node has at most one parent and the children graph has no cycle (glTF 2.0 §3.5.3:
  // the nodes form disjoint strict trees).
  void node_graph() {
    const auto nodes = root_.find("nodes");
    if (!nodes) return;
    std::vector<int> parent(counts_.nodes, -1);
    for (std::size_t i = 0; i < counts_.nodes; ++i) {
      const Node n = (*nodes)[i];
      if (auto c = n.find("children")) {
        for (std::size_t k = 0; k < c->size(); ++k) {
          const auto child = static_cast<std::size_t>((*c)[k].integer(0, INT32_MAX));
          if (child == i) (*c)[k].fail("node " + std::to_string(i) + " is its own child");
          if (parent[child] >= 0)
            (*c)[k].fail("node " + std::to_string(child) + " already has parent " + std::to_string(parent[child]) + " (nodes form trees)");
          parent[child] = static_cast<int>(i);
        }
      }
    }
    // A cycle: following parents from some node never reaches a root.
    for (std::size_t i = 0; i < counts_.nodes; ++i) {
      std::size_t steps = 0;
      for (int p = parent[i]; p >= 0; p = parent[static_cast<std::size_t>(p)])
        if (++steps > counts_.nodes)
          throw SceneError(file_, "/nodes/" + std::to_string(i) + "/children",
                           "node " + std::to_string(i) + " is in a cycle of children (nodes form trees)");
    }
  }

  const std::string& file_;
  Node root_;
  Counts counts_;
  GltfSchemaResult result_;
};

}  // namespace

GltfSchemaResult check_gltf_schema(const std::string& file, const nlohmann::json& root) { return Checker(file, root).run(); }

}  // namespace ffr
