// scenes/model_gltf.cpp — glTF 2.0 (.gltf with embedded or external buffers and images, .glb)
// into a Model (scenes/model.h) through tinygltf.
// Order: the container (GLB header and chunks) and the JSON are checked first, then the schema
// (scenes/model_gltf_schema.h, located by JSON pointers), then tinygltf parses with ffraster's
// file reader and image hook, then every accessor read is bounds-checked here (tinygltf does not
// check accessors against their buffers), every index against the vertex count, every float for
// finiteness, and the default scene's node trees are walked for meshes and cameras.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scenes/error.h"
#include "scenes/input_file.h"
#include "scenes/model.h"
#include "scenes/model_gltf_schema.h"
#include "scenes/scene_json.h"
#include "scenes/tangent.h"
#include "scenes/tinygltf.h"

namespace ffr {

namespace {

namespace fs = std::filesystem;

std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
         static_cast<std::uint32_t>(p[3]) << 24;
}

// What the callbacks share with the loader: the file's folder, the limits, the first error a
// callback met (rethrown once tinygltf returns), the encoded image bytes by image index.
struct Context {
  std::string file, base_dir;
  const ModelOptions* options = nullptr;
  tinygltf::Model* model = nullptr;
  std::optional<SceneError> error;
  std::map<int, std::vector<std::uint8_t>> encoded;
  std::map<std::string, std::string> read_failures;  // uri -> why
};

bool fs_exists(const std::string& path, void* user) {
  auto* ctx = static_cast<Context*>(user);
  if (ctx->base_dir.empty()) return false;
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string fs_expand(const std::string& path, void*) { return path; }

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<Context*>(user);
  try {
    const std::string bytes = read_input_file(path, "a glTF buffer", FileKind::Regular,
                                              static_cast<std::uint64_t>(ctx->options->max_file_bytes),
                                              "raise it with --limit obj_bytes=N");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const SceneError& e) {
    ctx->read_failures[path] = e.message;
    if (err) *err += e.message + "\n";
    return false;
  }
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "ffraster does not write glTF files\n";
  return false;
}

// tinygltf's image hook: keep the encoded bytes; they are decoded later, only for the images a
// material uses, by ffraster's guarded reader. A bufferView image is bounds-checked first.
bool image_hook(tinygltf::Image* image, const int index, std::string*, std::string*, int, int, const unsigned char* bytes, int size,
                void* user) {
  auto* ctx = static_cast<Context*>(user);
  if (image->bufferView >= 0) {
    const auto& views = ctx->model->bufferViews;
    const auto bv = static_cast<std::size_t>(image->bufferView);
    if (bv >= views.size() || views[bv].buffer < 0 || static_cast<std::size_t>(views[bv].buffer) >= ctx->model->buffers.size()) {
      ctx->error.emplace(ctx->file, "/images/" + std::to_string(index) + "/bufferView", "no such bufferView");
      return false;
    }
    const auto& v = views[bv];
    const std::size_t have = ctx->model->buffers[static_cast<std::size_t>(v.buffer)].data.size();
    if (v.byteOffset > have || v.byteLength > have - v.byteOffset) {
      ctx->error.emplace(ctx->file, "/bufferViews/" + std::to_string(bv),
                         "bytes " + std::to_string(v.byteOffset) + ".." + std::to_string(v.byteOffset + v.byteLength) +
                             " are past the end of buffer " + std::to_string(v.buffer) + " (" + std::to_string(have) + " bytes)");
      return false;
    }
  }
  if (size < 0) size = 0;
  ctx->encoded[index].assign(bytes, bytes + size);
  return true;
}

std::string first_line(std::string s) {
  if (auto p = s.find('\n'); p != std::string::npos) s.resize(p);
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '.')) s.pop_back();
  return s;
}

// tinygltf names places as "buffer[2]", "accessor[3]", "image[0]": turned into a JSON pointer.
std::string pointer_from_tinygltf(const std::string& message) {
  static const std::regex re(R"((buffer|bufferView|accessor|image|mesh|node|material|texture|sampler|camera|skin|scene|animation)s?\[(\d+)\])");
  std::smatch m;
  if (!std::regex_search(message, m, re)) return {};
  std::string kind = m[1];
  const std::string plural = kind == "bufferView" ? "bufferViews" : kind + "s";
  return "/" + plural + "/" + m[2].str();
}

// --- accessors ---------------------------------------------------------------------------------

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int component_bytes(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

double read_component(const std::uint8_t* p, int ct, bool normalized) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return le32(p);
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
  }
}

class Reader {
 public:
  Reader(const tinygltf::Model& m, const std::string& file, const ModelOptions& o) : m_(m), file_(file), o_(o) {}

  [[noreturn]] void fail(const std::string& where, const std::string& message) const { throw SceneError(file_, where, message); }

  const tinygltf::Accessor& accessor(int index, const std::string& used_at) const {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size()) fail(used_at, "accessor " + std::to_string(index) + " does not exist");
    return m_.accessors[static_cast<std::size_t>(index)];
  }

  // Accessor `index` as doubles, `components` per element (its type must have that many), every
  // value finite. Sparse accessors are refused (ffraster does not implement them).
  std::vector<double> read(int index, std::initializer_list<int> types, const std::string& used_at, int* components_out = nullptr) const {
    const tinygltf::Accessor& a = accessor(index, used_at);
    const std::string where = "/accessors/" + std::to_string(index);
    if (std::find(types.begin(), types.end(), a.type) == types.end())
      fail(where, "accessor type " + type_name(a.type) + " cannot be used as " + used_at);
    if (a.sparse.isSparse) fail(where, "sparse accessors are not supported by ffraster");
    const int nc = component_count(a.type), cb = component_bytes(a.componentType);
    if (nc == 0 || cb == 0) fail(where, "unknown type or componentType");
    if (components_out) *components_out = nc;
    if (a.count > static_cast<std::size_t>(o_.mesh.max_vertices) * 3 + 3)
      fail(where, "count " + std::to_string(a.count) + " is over the vertex limit of " + std::to_string(o_.mesh.max_vertices) +
                      " (raise it with --limit vertices=N)");
    std::vector<double> out(a.count * static_cast<std::size_t>(nc), 0.0);
    if (a.bufferView < 0) return out;  // all zeros (glTF 2.0 §3.6.2.4; only meaningful with sparse)
    if (static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size()) fail(where + "/bufferView", "no such bufferView");
    const tinygltf::BufferView& v = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::string vwhere = "/bufferViews/" + std::to_string(a.bufferView);
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m_.buffers.size()) fail(vwhere + "/buffer", "no such buffer");
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(v.buffer)].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
      fail(vwhere, "bytes " + std::to_string(v.byteOffset) + ".." + std::to_string(v.byteOffset + v.byteLength) + " are past the end of buffer " +
                       std::to_string(v.buffer) + " (" + std::to_string(data.size()) + " bytes)");
    const std::size_t elem = static_cast<std::size_t>(nc) * static_cast<std::size_t>(cb);
    // Matrices of 1- and 2-byte components have padded columns (§3.6.2.4); not read here.
    if ((a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3) && cb < 4) fail(where, "padded matrix accessors are not supported");
    const std::size_t stride = v.byteStride ? v.byteStride : elem;
    if (stride < elem) fail(vwhere + "/byteStride", "byteStride " + std::to_string(stride) + " is smaller than one element (" + std::to_string(elem) + " bytes)");
    if (a.byteOffset % static_cast<std::size_t>(cb) != 0) fail(where + "/byteOffset", "byteOffset is not a multiple of the component size");
    const std::size_t need = a.byteOffset + stride * (a.count - 1) + elem;
    if (a.byteOffset > v.byteLength || need > v.byteLength)
      fail(where, "its " + std::to_string(a.count) + " elements need " + std::to_string(need) + " bytes of bufferView " + std::to_string(a.bufferView) +
                      ", which has " + std::to_string(v.byteLength));
    const std::uint8_t* base = data.data() + v.byteOffset + a.byteOffset;
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < nc; ++c) {
        const double x = read_component(base + i * stride + static_cast<std::size_t>(c * cb), a.componentType, a.normalized);
        if (!std::isfinite(x)) fail(where, "element " + std::to_string(i) + " is not finite (" + std::to_string(x) + ")");
        out[i * static_cast<std::size_t>(nc) + static_cast<std::size_t>(c)] = x;
      }
    return out;
  }

  static std::string type_name(int t) {
    switch (t) {
      case TINYGLTF_TYPE_SCALAR: return "SCALAR";
      case TINYGLTF_TYPE_VEC2: return "VEC2";
      case TINYGLTF_TYPE_VEC3: return "VEC3";
      case TINYGLTF_TYPE_VEC4: return "VEC4";
      case TINYGLTF_TYPE_MAT2: return "MAT2";
      case TINYGLTF_TYPE_MAT3: return "MAT3";
      case TINYGLTF_TYPE_MAT4: return "MAT4";
      default: return "?";
    }
  }

 private:
  const tinygltf::Model& m_;
  const std::string& file_;
  const ModelOptions& o_;
};

glm::mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = static_cast<float>(n.matrix[static_cast<std::size_t>(c * 4 + r)]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::vec3(static_cast<float>(n.translation[0]), static_cast<float>(n.translation[1]), static_cast<float>(n.translation[2])));
  if (n.rotation.size() == 4) {
    glm::quat q(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]), static_cast<float>(n.rotation[1]),
                static_cast<float>(n.rotation[2]));
    const float len = glm::length(q);
    if (len > 0 && std::isfinite(len)) m = m * glm::mat4_cast(q / len);
  }
  if (n.scale.size() == 3)
    m = glm::scale(m, glm::vec3(static_cast<float>(n.scale[0]), static_cast<float>(n.scale[1]), static_cast<float>(n.scale[2])));
  return m;
}

Filter gl_filter(int f, Filter fallback) {
  switch (f) {
    case 9728: return Filter::Nearest;
    case 9729: return Filter::Linear;
    case 9984: return Filter::NearestMipmapNearest;
    case 9985: return Filter::LinearMipmapNearest;
    case 9986: return Filter::NearestMipmapLinear;
    case 9987: return Filter::LinearMipmapLinear;
    default: return fallback;
  }
}

Wrap gl_wrap(int w) {
  switch (w) {
    case 33071: return Wrap::ClampToEdge;
    case 33648: return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;
  }
}

class Builder {
 public:
  Builder(const tinygltf::Model& m, Context& ctx, Model& out, const ModelOptions& o)
      : m_(m), ctx_(ctx), out_(out), o_(o), reader_(m, ctx.file, o) {}

  void build() {
    materials();
    std::vector<int> roots;
    if (m_.defaultScene >= 0 || !m_.scenes.empty()) {
      const auto s = static_cast<std::size_t>(std::max(m_.defaultScene, 0));
      if (s >= m_.scenes.size()) reader_.fail("/scene", "scene " + std::to_string(s) + " does not exist");
      roots = m_.scenes[s].nodes;
      scene_label_ = "scene " + std::to_string(s);
    } else {
      // No scenes: every root node (one with no parent).
      std::vector<bool> child(m_.nodes.size(), false);
      for (const auto& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
      for (std::size_t i = 0; i < m_.nodes.size(); ++i)
        if (!child[i]) roots.push_back(static_cast<int>(i));
      scene_label_ = "the root nodes (the file has no scenes)";
    }
    for (int r : roots) walk(r, glm::mat4(1.0f), 0);
    if (skipped_points_lines_ > 0)
      warn("skipped " + std::to_string(skipped_points_lines_) + " point and line primitive" + (skipped_points_lines_ == 1 ? "" : "s") +
           " (ffraster draws triangles; the first is " + first_skipped_ + ")");
    if (skinned_ > 0) warn("skins are drawn in the bind pose (" + std::to_string(skinned_) + " skinned node" + (skinned_ == 1 ? "" : "s") + ")");
    if (morphed_ > 0) warn("morph targets are drawn in the base shape (" + std::to_string(morphed_) + " primitive" + (morphed_ == 1 ? "" : "s") + ")");
    if (!m_.animations.empty()) warn("animations are not played (" + std::to_string(m_.animations.size()) + "); the nodes are drawn at rest");
    if (colors_ > 0) warn("vertex colours (COLOR_0) are ignored (" + std::to_string(colors_) + " primitive" + (colors_ == 1 ? "" : "s") + ")");
    if (no_position_ > 0) warn("skipped " + std::to_string(no_position_) + " primitive(s) without POSITION");
    if (blend_ > 0) warn("alphaMode MASK and BLEND are drawn opaque (" + std::to_string(blend_) + " material" + (blend_ == 1 ? "" : "s") + ")");
    if (coord_mismatch_ > 0)
      warn("normal maps whose texCoord or KHR_texture_transform differ from the base colour texture's are sampled with the base's coordinates (" +
           std::to_string(coord_mismatch_) + " material" + (coord_mismatch_ == 1 ? "" : "s") + ")");
  }

 private:
  void warn(std::string s) { out_.warnings.push_back(std::move(s)); }

  // Decodes glTF image `index` (once) into out_.images; returns its index there, or -1.
  int image(int texture_index, const std::string& where) {
    const auto& t = m_.textures[static_cast<std::size_t>(texture_index)];
    if (t.source < 0) {
      warn(where + ": texture " + std::to_string(texture_index) + " has no source image ffraster can read; drawn without it");
      return -1;
    }
    if (auto it = decoded_.find(t.source); it != decoded_.end()) return it->second;
    const tinygltf::Image& img = m_.images[static_cast<std::size_t>(t.source)];
    const std::string iwhere = "/images/" + std::to_string(t.source);
    std::string ext;
    if (img.mimeType == "image/png") ext = ".png";
    else if (img.mimeType == "image/jpeg") ext = ".jpg";
    ModelImage mi;
    mi.label = iwhere;
    if (auto e = ctx_.encoded.find(t.source); e != ctx_.encoded.end()) {
      if (ext.empty()) {
        // A data URI's mime type; else guess from the bytes (PNG and JPEG signatures).
        const auto& b = e->second;
        if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P') ext = ".png";
        else if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8) ext = ".jpg";
        else reader_.fail(iwhere, "image of type \"" + img.mimeType + "\" is not supported (PNG and JPEG are)");
      }
      try {
        mi.image = read_image_memory(e->second, ctx_.file + iwhere + ext, o_.images);
      } catch (const SceneError& err) {
        reader_.fail(iwhere, "cannot decode the image: " + err.message);
      }
    } else if (!img.uri.empty()) {
      if (ctx_.base_dir.empty()) reader_.fail(iwhere + "/uri", "external image \"" + img.uri + "\" cannot be read from memory");
      std::string uri = img.uri;
      // %-decoding as tinygltf does for buffers.
      std::string decoded;
      for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
          decoded += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          decoded += uri[i];
        }
      }
      const std::string path = (fs::path(ctx_.base_dir) / decoded).lexically_normal().string();
      try {
        mi.image = read_image(path, o_.images);
      } catch (const SceneError& err) {
        reader_.fail(iwhere + "/uri", "cannot use image \"" + img.uri + "\": " + err.message);
      }
    } else {
      reader_.fail(iwhere, "the image has no data");
    }
    const int k = static_cast<int>(out_.images.size());
    out_.images.push_back(std::move(mi));
    decoded_[t.source] = k;
    return k;
  }

  ModelTextureRef texture_ref(const tinygltf::TextureInfo& ti, int tex_coord_fallback, const tinygltf::ExtensionMap& ext, const std::string& where) {
    (void)tex_coord_fallback;
    ModelTextureRef r;
    r.texcoord = ti.texCoord;
    if (ti.index < 0) return r;
    r.image = image(ti.index, where);
    const auto& t = m_.textures[static_cast<std::size_t>(ti.index)];
    r.sampler.min_filter = Filter::LinearMipmapLinear;
    r.sampler.mag_filter = Filter::Linear;
    if (t.sampler >= 0) {
      const auto& s = m_.samplers[static_cast<std::size_t>(t.sampler)];
      r.sampler.min_filter = gl_filter(s.minFilter, Filter::LinearMipmapLinear);
      r.sampler.mag_filter = gl_filter(s.magFilter, Filter::Linear);
      if (r.sampler.mag_filter != Filter::Nearest) r.sampler.mag_filter = Filter::Linear;
      r.sampler.wrap_s = gl_wrap(s.wrapS);
      r.sampler.wrap_t = gl_wrap(s.wrapT);
    }
    if (auto it = ext.find("KHR_texture_transform"); it != ext.end() && it->second.IsObject()) {
      const tinygltf::Value& x = it->second;
      glm::vec2 offset{0, 0}, scale{1, 1};
      double rotation = 0;
      auto vec2 = [&](const char* key, glm::vec2& v) {
        if (x.Has(key) && x.Get(key).IsArray() && x.Get(key).ArrayLen() == 2)
          for (int i = 0; i < 2; ++i)
            if (x.Get(key).Get(i).IsNumber()) v[i] = static_cast<float>(x.Get(key).Get(i).GetNumberAsDouble());
      };
      vec2("offset", offset);
      vec2("scale", scale);
      if (x.Has("rotation") && x.Get("rotation").IsNumber()) rotation = x.Get("rotation").GetNumberAsDouble();
      if (x.Has("texCoord") && x.Get("texCoord").IsInt()) r.texcoord = x.Get("texCoord").GetNumberAsInt();
      const float c = static_cast<float>(std::cos(rotation)), s = static_cast<float>(std::sin(rotation));
      // KHR_texture_transform: uv' = T R S uv, R = [cos sin; -sin cos] (columns below).
      const glm::mat3 T(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
      const glm::mat3 R(c, -s, 0, s, c, 0, 0, 0, 1);
      const glm::mat3 S(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
      r.uv_transform = T * R * S;
    }
    return r;
  }

  void materials() {
    for (std::size_t i = 0; i < m_.materials.size(); ++i) {
      const tinygltf::Material& g = m_.materials[i];
      const std::string where = "/materials/" + std::to_string(i);
      ModelMaterial mm;
      mm.label = where + (g.name.empty() ? "" : " (\"" + g.name + "\")");
      const auto& f = g.pbrMetallicRoughness.baseColorFactor;
      if (f.size() == 4) mm.color = glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]), 1.0f);
      if (g.alphaMode == "MASK" || g.alphaMode == "BLEND") ++blend_;
      mm.base = texture_ref(g.pbrMetallicRoughness.baseColorTexture, 0, g.pbrMetallicRoughness.baseColorTexture.extensions,
                            where + "/pbrMetallicRoughness/baseColorTexture");
      tinygltf::TextureInfo nt;
      nt.index = g.normalTexture.index;
      nt.texCoord = g.normalTexture.texCoord;
      mm.normal = texture_ref(nt, 0, g.normalTexture.extensions, where + "/normalTexture");
      mm.normal_scale = static_cast<float>(g.normalTexture.scale);
      mm.double_sided = g.doubleSided;
      if (mm.base.image >= 0 && mm.normal.image >= 0 && (mm.base.texcoord != mm.normal.texcoord || mm.base.uv_transform != mm.normal.uv_transform))
        ++coord_mismatch_;
      out_.materials.push_back(std::move(mm));
    }
  }

  void walk(int index, const glm::mat4& parent, int depth) {
    if (depth > 1024) reader_.fail("/nodes/" + std::to_string(index), "the node tree is deeper than 1024");
    const tinygltf::Node& n = m_.nodes.at(static_cast<std::size_t>(index));
    const glm::mat4 world = parent * node_matrix(n);
    const std::string nwhere = "/nodes/" + std::to_string(index);
    if (n.skin >= 0) ++skinned_;
    if (n.camera >= 0) camera(n.camera, world, nwhere);
    if (n.mesh >= 0) mesh(n.mesh, world, index);
    for (int c : n.children) walk(c, world, depth + 1);
  }

  void camera(int index, const glm::mat4& world, const std::string& nwhere) {
    const tinygltf::Camera& c = m_.cameras.at(static_cast<std::size_t>(index));
    ModelCamera mc;
    mc.label = "/cameras/" + std::to_string(index) + " (" + nwhere + ")";
    mc.eye = glm::vec3(world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 fwd = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    const glm::vec3 up = glm::vec3(world * glm::vec4(0, 1, 0, 0));
    const float fl = glm::length(fwd), ul = glm::length(up);
    if (!(fl > 0) || !(ul > 0) || !std::isfinite(fl) || !std::isfinite(ul)) {
      warn(mc.label + ": the camera's node matrix is singular; camera not used");
      return;
    }
    mc.target = mc.eye + fwd / fl;
    mc.up = up / ul;
    if (c.type == "orthographic") {
      mc.perspective = false;
      mc.ortho_height = static_cast<float>(2.0 * std::abs(c.orthographic.ymag));
      if (c.orthographic.ymag != 0) mc.aspect = static_cast<float>(std::abs(c.orthographic.xmag / c.orthographic.ymag));
      mc.near = static_cast<float>(c.orthographic.znear);
      mc.far = static_cast<float>(c.orthographic.zfar);
      if (!(mc.ortho_height > 0)) return warn(mc.label + ": ymag is 0; camera not used");
    } else {
      mc.fov_y_degrees = static_cast<float>(c.perspective.yfov * 180.0 / 3.14159265358979323846);
      mc.near = static_cast<float>(c.perspective.znear);
      mc.far = c.perspective.zfar > 0 ? static_cast<float>(c.perspective.zfar) : mc.near * 1e5f;
      mc.aspect = static_cast<float>(c.perspective.aspectRatio);
    }
    if (!(mc.far > mc.near) || !(mc.near >= 0)) return warn(mc.label + ": znear and zfar are not in order; camera not used");
    if (mc.perspective && !(mc.near > 0)) return warn(mc.label + ": znear is 0; camera not used");
    out_.cameras.push_back(mc);
  }

  void mesh(int index, const glm::mat4& world, int node) {
    const tinygltf::Mesh& gm = m_.meshes.at(static_cast<std::size_t>(index));
    for (std::size_t p = 0; p < gm.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = gm.primitives[p];
      const std::string where = "/meshes/" + std::to_string(index) + "/primitives/" + std::to_string(p);
      if (prim.mode >= 0 && prim.mode <= 3) {
        if (skipped_points_lines_++ == 0) first_skipped_ = where;
        continue;
      }
      if (prim.mode > 6) reader_.fail(where + "/mode", "unknown mode " + std::to_string(prim.mode));
      if (!prim.targets.empty()) ++morphed_;
      const auto pos_it = prim.attributes.find("POSITION");
      if (pos_it == prim.attributes.end()) {
        ++no_position_;
        continue;
      }
      if (prim.attributes.contains("COLOR_0")) ++colors_;
      ModelPart part;
      part.label = where + " (node " + std::to_string(node) + (gm.name.empty() ? "" : ", mesh \"" + gm.name + "\"") + ")";
      part.transform = world;
      part.material = prim.material;
      Mesh& mesh = part.mesh;
      const std::vector<double> pos = reader_.read(pos_it->second, {TINYGLTF_TYPE_VEC3}, where + "/attributes/POSITION");
      const std::size_t n = pos.size() / 3;
      if (n > o_.mesh.max_vertices)
        reader_.fail(where + "/attributes/POSITION", std::to_string(n) + " vertices, more than the limit of " + std::to_string(o_.mesh.max_vertices) +
                                                         " (raise it with --limit vertices=N)");
      mesh.positions.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        mesh.positions[i] = glm::vec3(static_cast<float>(pos[3 * i]), static_cast<float>(pos[3 * i + 1]), static_cast<float>(pos[3 * i + 2]));
      auto same_count = [&](const char* name, std::size_t count) {
        if (count != n)
          reader_.fail(where + "/attributes/" + name, "accessor " + std::to_string(prim.attributes.at(name)) + " has " + std::to_string(count) +
                                                          " elements, POSITION has " + std::to_string(n));
      };
      bool has_normals = false;
      if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
        const auto v = reader_.read(it->second, {TINYGLTF_TYPE_VEC3}, where + "/attributes/NORMAL");
        same_count("NORMAL", v.size() / 3);
        mesh.normals.resize(n);
        std::size_t zero = 0;
        for (std::size_t i = 0; i < n; ++i) {
          glm::vec3 q(static_cast<float>(v[3 * i]), static_cast<float>(v[3 * i + 1]), static_cast<float>(v[3 * i + 2]));
          const float len = glm::length(q);
          if (!(len > 0) || !std::isfinite(len)) {
            ++zero;
            q = glm::vec3(0, 0, 1);
          } else {
            q /= len;
          }
          mesh.normals[i] = q;
        }
        if (zero > 0) warn(where + ": " + std::to_string(zero) + " normals of length 0 (replaced by +z)");
        has_normals = true;
      }
      // Texture coordinates: the set the base colour texture reads (else the normal map's, else 0),
      // with its KHR_texture_transform, then v flipped (glTF's v runs down the image, GL's t up).
      const ModelMaterial* mat = part.material >= 0 ? &out_.materials.at(static_cast<std::size_t>(part.material)) : nullptr;
      const ModelTextureRef* ref = mat ? (mat->base.image >= 0 ? &mat->base : mat->normal.image >= 0 ? &mat->normal : nullptr) : nullptr;
      const int set = ref ? ref->texcoord : 0;
      const std::string uvname = "TEXCOORD_" + std::to_string(set);
      if (auto it = prim.attributes.find(uvname); it != prim.attributes.end()) {
        const auto v = reader_.read(it->second, {TINYGLTF_TYPE_VEC2}, where + "/attributes/" + uvname);
        same_count(uvname.c_str(), v.size() / 2);
        const glm::mat3 t = ref ? ref->uv_transform : glm::mat3(1.0f);
        mesh.uvs.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          const glm::vec3 uv = t * glm::vec3(static_cast<float>(v[2 * i]), static_cast<float>(v[2 * i + 1]), 1.0f);
          mesh.uvs[i] = glm::vec2(uv.x, 1.0f - uv.y);
        }
        part.has_uvs = true;
      } else if (ref) {
        warn(where + ": the material's texture reads " + uvname + ", which the primitive does not have; drawn untextured");
      }
      // Indices, then the triangles of the mode.
      std::vector<std::uint32_t> idx;
      if (prim.indices >= 0) {
        const tinygltf::Accessor& ia = reader_.accessor(prim.indices, where + "/indices");
        if (ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
          reader_.fail("/accessors/" + std::to_string(prim.indices), "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        if (ia.normalized) reader_.fail("/accessors/" + std::to_string(prim.indices) + "/normalized", "indices must not be normalized");
        const auto v = reader_.read(prim.indices, {TINYGLTF_TYPE_SCALAR}, where + "/indices");
        idx.resize(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
          if (v[i] >= static_cast<double>(n))
            reader_.fail("/accessors/" + std::to_string(prim.indices),
                         "index " + std::to_string(static_cast<std::uint64_t>(v[i])) + " (element " + std::to_string(i) + ") is past the vertex count of " +
                             where + " (" + std::to_string(n) + " vertices)");
          idx[i] = static_cast<std::uint32_t>(v[i]);
        }
      } else {
        idx.resize(n);
        for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
      }
      const std::string count_where = prim.indices >= 0 ? "/accessors/" + std::to_string(prim.indices) : where + "/attributes/POSITION";
      const int mode = prim.mode < 0 ? 4 : prim.mode;
      if (mode == 4) {
        if (idx.size() % 3 != 0)
          reader_.fail(count_where, std::to_string(idx.size()) + " vertices for TRIANGLES (" + where + "), not a multiple of 3");
        mesh.indices = std::move(idx);
      } else {
        if (idx.size() < 3) reader_.fail(count_where, std::to_string(idx.size()) + " vertices for a triangle strip or fan (" + where + "), fewer than 3");
        for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
          if (mode == 5) {
            if (i % 2 == 0) mesh.indices.insert(mesh.indices.end(), {idx[i], idx[i + 1], idx[i + 2]});
            else mesh.indices.insert(mesh.indices.end(), {idx[i + 1], idx[i], idx[i + 2]});
          } else {
            mesh.indices.insert(mesh.indices.end(), {idx[i + 1], idx[i + 2], idx[0]});
          }
        }
      }
      if (mesh.indices.size() > o_.mesh.max_indices)
        reader_.fail(count_where, std::to_string(mesh.indices.size()) + " indices, more than the limit of " + std::to_string(o_.mesh.max_indices) +
                                      " (raise it with --limit indices=N)");
      // A mirroring node matrix turns CCW into CW on screen: re-wind the triangles.
      if (glm::determinant(glm::mat3(world)) < 0)
        for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) std::swap(mesh.indices[k + 1], mesh.indices[k + 2]);
      // No normals: flat normals (glTF 2.0 §3.7.2.1), each triangle its own vertices.
      if (!has_normals) {
        Mesh flat;
        flat.positions.reserve(mesh.indices.size());
        for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
          const glm::vec3 a = mesh.positions[mesh.indices[k]], b = mesh.positions[mesh.indices[k + 1]], c = mesh.positions[mesh.indices[k + 2]];
          glm::vec3 fn = glm::cross(b - a, c - a);
          const float len = glm::length(fn);
          fn = len > 0 && std::isfinite(len) ? fn / len : glm::vec3(0, 0, 1);
          for (int j = 0; j < 3; ++j) {
            const std::uint32_t v = mesh.indices[k + static_cast<std::size_t>(j)];
            flat.positions.push_back(mesh.positions[v]);
            flat.normals.push_back(fn);
            if (part.has_uvs) flat.uvs.push_back(mesh.uvs[v]);
            flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size() - 1));
          }
        }
        mesh = std::move(flat);
      } else if (auto it = prim.attributes.find("TANGENT"); it != prim.attributes.end() && part.has_uvs) {
        const auto v = reader_.read(it->second, {TINYGLTF_TYPE_VEC4}, where + "/attributes/TANGENT");
        same_count("TANGENT", v.size() / 4);
        mesh.tangents.resize(n);
        mesh.bitangents.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          glm::vec3 t(static_cast<float>(v[4 * i]), static_cast<float>(v[4 * i + 1]), static_cast<float>(v[4 * i + 2]));
          const float w = v[4 * i + 3] < 0 ? -1.0f : 1.0f;
          const glm::vec3 nn = mesh.normals[i];
          t = t - nn * glm::dot(nn, t);
          const float len = glm::length(t);
          if (!(len > 1e-12f)) {
            t = std::abs(nn.x) < 0.9f ? glm::normalize(glm::cross(glm::vec3(1, 0, 0), nn)) : glm::normalize(glm::cross(glm::vec3(0, 1, 0), nn));
          } else {
            t /= len;
          }
          mesh.tangents[i] = glm::vec4(t, w);
          mesh.bitangents[i] = w * glm::cross(nn, t);
        }
        part.has_tangents = true;
      }
      if (part.has_uvs && !part.has_tangents) {
        try {
          compute_tangents(mesh);
          part.has_tangents = true;
        } catch (const std::invalid_argument&) {
        }
      }
      if (mesh.indices.empty()) continue;
      out_.parts.push_back(std::move(part));
    }
  }

  const tinygltf::Model& m_;
  Context& ctx_;
  Model& out_;
  const ModelOptions& o_;
  Reader reader_;
  std::map<int, int> decoded_;
  std::string scene_label_, first_skipped_;
  std::size_t skipped_points_lines_ = 0, skinned_ = 0, morphed_ = 0, colors_ = 0, no_position_ = 0, blend_ = 0, coord_mismatch_ = 0;
};

}  // namespace


Model parse_gltf(const std::string& bytes, const std::string& name, const std::string& base_dir, const ModelOptions& options) {
  Model model;
  model.file = name;
  const auto* b = reinterpret_cast<const std::uint8_t*>(bytes.data());
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string json_text;
  if (binary) {
    if (bytes.size() < 20) throw SceneError(name, "", "a GLB file needs a 12-byte header and a JSON chunk; it has " + std::to_string(bytes.size()) + " bytes");
    const std::uint32_t version = le32(b + 4), length = le32(b + 8), json_len = le32(b + 12), json_type = le32(b + 16);
    if (version == 1) throw SceneError(name, "GLB header", "glTF 1.0 is not supported");
    if (version != 2) throw SceneError(name, "GLB header", "GLB version " + std::to_string(version) + " is not supported (ffraster reads version 2)");
    if (length > bytes.size())
      throw SceneError(name, "GLB header", "declares " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));
    if (json_type != 0x4E4F534Au) throw SceneError(name, "GLB chunk 0", "the first chunk is not JSON");
    if (std::uint64_t{20} + json_len > length) throw SceneError(name, "GLB chunk 0", "the JSON chunk runs past the end of the file");
    json_text.assign(bytes.data() + 20, json_len);
  } else {
    json_text = bytes;
  }
  const sj::Json json = sj::parse(json_text, name, 256);
  const GltfSchemaResult schema = check_gltf_schema(name, json);
  if (!schema.used_ignored.empty()) {
    std::string list;
    for (const auto& e : schema.used_ignored) list += (list.empty() ? "" : ", ") + e;
    model.warnings.push_back("extensions used and ignored (not required): " + list);
  }

  // External buffers must be readable files (tinygltf would only say "File not found").
  if (json.contains("buffers") && json["buffers"].is_array())
    for (std::size_t i = 0; i < json["buffers"].size(); ++i) {
      const auto& buf = json["buffers"][i];
      if (!buf.contains("uri") || !buf["uri"].is_string()) continue;
      const std::string uri = buf["uri"].get<std::string>();
      if (uri.starts_with("data:")) continue;
      const std::string where = "/buffers/" + std::to_string(i) + "/uri";
      if (base_dir.empty()) throw SceneError(name, where, "external buffer \"" + uri + "\" cannot be read from memory");
      try {
        check_input_file((fs::path(base_dir) / uri).lexically_normal().string(), "a glTF buffer", FileKind::Regular);
      } catch (const SceneError& e) {
        throw SceneError(name, where, "cannot read buffer \"" + uri + "\": " + e.message);
      }
    }

  Context ctx;
  ctx.file = name;
  ctx.base_dir = base_dir;
  ctx.options = &options;
  tinygltf::Model tm;
  ctx.model = &tm;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(image_hook, &ctx);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{fs_exists, fs_expand, fs_read, fs_write, &ctx});
  std::string err, warn;
  const std::string dir = base_dir.empty() ? std::string(".") : base_dir;
  bool ok;
  if (binary)
    ok = loader.LoadBinaryFromMemory(&tm, &err, &warn, b, static_cast<unsigned int>(std::min<std::size_t>(bytes.size(), UINT32_MAX)), dir);
  else
    ok = loader.LoadASCIIFromString(&tm, &err, &warn, bytes.data(), static_cast<unsigned int>(std::min<std::size_t>(bytes.size(), UINT32_MAX)), dir);
  if (ctx.error) throw *ctx.error;
  if (!ok) {
    std::string e = first_line(err.empty() ? warn : err);
    std::string where = pointer_from_tinygltf(e);
    // A buffer file that could not be read: say why, at the buffer's uri.
    for (const auto& [path, why] : ctx.read_failures) {
      const std::string uri = fs::path(path).filename().string();
      for (std::size_t i = 0; i < tm.buffers.size() + 64; ++i) {
        const auto& arr = json.contains("buffers") && json["buffers"].is_array() ? json["buffers"] : sj::Json::array();
        if (i >= arr.size()) break;
        if (arr[i].is_object() && arr[i].contains("uri") && arr[i]["uri"].is_string() && fs::path(arr[i]["uri"].get<std::string>()).filename() == uri)
          throw SceneError(name, "/buffers/" + std::to_string(i) + "/uri", "cannot read buffer \"" + arr[i]["uri"].get<std::string>() + "\": " + why);
      }
    }
    throw SceneError(name, where, "tinygltf: " + (e.empty() ? std::string("cannot parse the file") : e));
  }
  Builder(tm, ctx, model, options).build();
  if (model.parts.empty()) throw SceneError(name, "", "has nothing ffraster can draw (no triangle primitives in the scene)" +
                                                            (model.warnings.empty() ? std::string() : "; " + model.warnings.front()));
  finish_model_bounds(model);
  return model;
}

Model load_gltf(const std::string& path, const ModelOptions& options) {
  const std::string bytes = read_input_file(path, "a glTF file", FileKind::Regular, static_cast<std::uint64_t>(options.max_file_bytes),
                                            "raise it with --limit obj_bytes=N");
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  return parse_gltf(bytes, path, dir, options);
}

}  // namespace ffr
