// scenes/scene_objects.cpp — the scene loader's techniques layer (scenes/README.md "camera",
// "light", "objects"): the camera, the light and its orbit, transforms, and objects checked
// against the technique descriptors of scenes/technique.cpp (roles, parameters, derived textures).
#include "scenes/scene_loader.h"

namespace ffr::scene_detail {

void Loader::camera(const Node& n) {
  n.expect_object({"eye", "target", "up", "projection", "fov_y", "near", "far", "height"}, "camera");
  Camera& c = scene_.camera;
  if (auto v = n.find("eye")) c.eye = read_vec3(*v, -1e6, 1e6);
  if (auto v = n.find("target")) c.target = read_vec3(*v, -1e6, 1e6);
  if (auto v = n.find("up")) c.up = read_direction(*v);
  if (glm::length(c.eye - c.target) < 1e-6f) n.fail("camera eye and target are the same point");
  if (glm::length(glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up))) < 1e-4f)
    n.fail("camera up is parallel to the viewing direction");
  if (auto v = n.find("projection")) {
    static constexpr std::string_view kProj[] = {"perspective", "orthographic"};
    const std::string& s = v->string();
    if (s != "perspective" && s != "orthographic")
      v->fail("unknown projection \"" + s + "\"" + sj::did_you_mean(s, kProj) + " (expected perspective or orthographic)");
    c.perspective = s == "perspective";
  }
  if (auto v = n.find("fov_y")) c.fov_y_degrees = v->number_f(0.01, 179.0);
  if (auto v = n.find("near")) c.near = v->number_f(1e-6, 1e6);
  if (auto v = n.find("far")) {
    c.far = v->number_f(1e-6, 1e7);
    if (c.far <= c.near) v->fail("far must be greater than near (" + std::to_string(c.near) + ")");
  }
  if (auto v = n.find("height")) c.ortho_height = v->number_f(1e-6, 1e6);
}

Orbit Loader::orbit(const Node& n) {
  n.expect_object({"axis", "center", "turns", "phase"}, "orbit");
  Orbit o;
  if (auto v = n.find("axis")) o.axis = read_direction(*v);
  if (auto v = n.find("center")) o.center = read_vec3(*v, -1e6, 1e6);
  if (auto v = n.find("turns")) o.turns = v->number(-1e6, 1e6);
  if (auto v = n.find("phase")) o.phase_degrees = v->number(-1e6, 1e6);
  return o;
}

void Loader::light(const Node& n) {
  n.expect_object({"type", "position", "direction", "ambient", "orbit"}, "light");
  Light l;
  if (auto v = n.find("type")) {
    static constexpr std::string_view kTypes[] = {"point", "directional"};
    const std::string& s = v->string();
    if (s != "point" && s != "directional")
      v->fail("unknown light type \"" + s + "\"" + sj::did_you_mean(s, kTypes) + " (expected point or directional)");
    l.directional = s == "directional";
  }
  if (auto v = n.find("position")) {
    if (l.directional) v->fail("a directional light has a \"direction\" (towards the light), not a position");
    l.position = read_vec3(*v, -1e6, 1e6);
  }
  if (auto v = n.find("direction")) {
    if (!l.directional) v->fail("a point light has a \"position\"; set \"type\": \"directional\" for a direction");
    l.direction = glm::normalize(read_direction(*v));
  }
  if (auto v = n.find("ambient")) l.ambient = v->number_f(0.0, 1.0);
  if (auto v = n.find("orbit")) l.orbit = orbit(*v);
  scene_.light = l;
}

glm::mat4 Loader::transform(const Node& n) {
  if (n.is_string() || n.is_array()) return read_matrix(n);
  n.expect_object({"translate", "rotate", "scale", "matrix"}, "a transform ({\"translate\", \"rotate\", \"scale\"}, or a matrix)");
  if (auto m = n.find("matrix")) {
    if (n.has("translate") || n.has("rotate") || n.has("scale")) m->fail("matrix replaces translate, rotate and scale; give one or the others");
    return read_matrix(*m);
  }
  glm::mat4 m(1.0f);
  if (auto v = n.find("translate")) m = glm::translate(m, read_vec3(*v, -1e6, 1e6));
  if (auto v = n.find("rotate")) {
    auto one = [&](const Node& r) {
      const auto a = r.numbers(4, -1e6, 1e6);
      const glm::vec3 axis(static_cast<float>(a[1]), static_cast<float>(a[2]), static_cast<float>(a[3]));
      if (glm::length(axis) < 1e-6f) r.fail("rotation axis is zero; expected [degrees, x, y, z]");
      m = glm::rotate(m, glm::radians(static_cast<float>(a[0])), axis);
    };
    if (v->is_array() && v->size() > 0 && (*v)[0].is_array()) {
      for (std::size_t i = 0; i < v->size(); ++i) one((*v)[i]);
    } else {
      one(*v);
    }
  }
  if (auto v = n.find("scale")) {
    if (v->is_number()) {
      const float s = v->number_f(1e-6, 1e6);
      m = glm::scale(m, glm::vec3(s));
    } else {
      m = glm::scale(m, read_vec3(*v, 1e-6, 1e6));
    }
  }
  return m;
}

void Loader::objects(const Node& n) {
  const std::size_t count = n.expect_array(0, SIZE_MAX, "an array of objects");
  if (static_cast<std::int64_t>(count) > limits_.max_passes)
    n.fail("has " + std::to_string(count) + " objects, more than the pass limit of " + std::to_string(limits_.max_passes));
  for (std::size_t i = 0; i < count; ++i) {
    Object o = object(n[i], i);
    if (const auto& model = scene_.meshes.at(o.mesh).model) {
      std::optional<Technique> t;
      if (n[i].has("technique")) t = o.technique;
      append_model_objects(scene_, *model, "#model:" + o.mesh, o, t, scene_.objects, scene_.warnings);
    } else {
      scene_.objects.push_back(std::move(o));
    }
  }
}

Object Loader::object(const Node& n, std::size_t index) {
  n.expect_object({"description", "mesh", "technique", "transform", "spin", "textures", "color", "uv_scale", "emboss_shift", "stage",
                   "lighting", "cull_face", "frame_length", "frame_width", "region"},
                  "an object");
  Object o;
  o.pointer = n.pointer();
  if (auto v = n.find("description")) v->string();
  if (auto v = n.find("technique")) o.technique = read_name<Technique>(*v, "technique");
  const Technique t = o.technique;
  const TechniqueDescriptor& td = technique_descriptor(t);
  const std::string tname(technique_name(t));

  // The mesh: a name, or an inline definition.
  const Node mn = n.at("mesh");
  if (mn.is_object()) {
    const std::string key = "#object" + std::to_string(index);
    scene_.meshes[key] = mesh(mn);
    o.mesh = key;
  } else {
    o.mesh = mn.reference(keys_of(scene_.meshes), "mesh");
  }
  const MeshDef& md = scene_.meshes.at(o.mesh);
  const bool model = md.model != nullptr;  // expanded into its parts by objects()
  if (!md.has_normals && !model) mn.fail("technique " + tname + " needs normals on the mesh");
  if (td.needs_uvs && !model && !md.has_uvs) mn.fail("technique " + tname + " needs texture coordinates (texcoords) on the mesh");
  if (td.needs_tangents && !model && !md.has_tangents) mn.fail("technique " + tname + " needs tangent frames, and they could not be computed");

  if (auto v = n.find("transform")) {
    o.model = transform(*v);
    // The light is moved into object space by the inverse: the matrix must have one.
    const float det = glm::determinant(o.model);
    bool invertible = std::isfinite(det) && det != 0.0f;
    if (invertible) {
      const glm::mat4 inv = glm::inverse(o.model);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) invertible &= std::isfinite(inv[c][r]) && std::isfinite(o.model[c][r]);
    }
    if (!invertible) v->fail("the transform is singular (it has no inverse)");
  }
  if (auto v = n.find("spin")) {
    v->expect_object({"axis", "turns", "phase"}, "spin");
    Spin s;
    if (auto a = v->find("axis")) s.axis = read_direction(*a);
    if (auto a = v->find("turns")) s.turns = a->number(-1e6, 1e6);
    if (auto a = v->find("phase")) s.phase_degrees = a->number(-1e6, 1e6);
    o.spin = s;
  }
  if (auto v = n.find("color")) o.color = read_color(*v);
  if (auto v = n.find("uv_scale")) {
    const auto s = v->numbers(2, -1e4, 1e4);
    o.uv_scale = {static_cast<float>(s[0]), static_cast<float>(s[1])};
  }
  // The parameters only some techniques take (the descriptor table, scenes/technique.cpp).
  auto param = [&](TechniqueParam p) -> std::optional<Node> {
    auto v = n.find(param_name(p));
    if (v)
      if (std::string why = param_refusal(p, t); !why.empty()) v->fail(why);
    return v;
  };
  if (auto v = param(TechniqueParam::Lighting)) o.lighting = v->boolean();
  if (auto v = n.find("cull_face")) o.cull = v->boolean();
  if (auto v = param(TechniqueParam::EmbossShift)) o.emboss_shift = v->number_f(-1.0, 1.0);
  if (auto v = param(TechniqueParam::Stage)) o.stage = read_name<EmbossStage>(*v, "emboss stage");
  if (auto v = param(TechniqueParam::FrameLength)) o.frame_length = v->number_f(1e-6, 1e6);
  if (auto v = param(TechniqueParam::FrameWidth)) o.frame_width_px = v->number_f(0.1, 100.0);
  if (auto v = n.find("region")) {
    const auto r = v->numbers(4, 0.0, 1.0);
    if (r[2] <= 0 || r[3] <= 0) v->fail("region width and height must be positive");
    if (r[0] + r[2] > 1.0 + 1e-9 || r[1] + r[3] > 1.0 + 1e-9) v->fail("region must lie inside [0, 1] x [0, 1] (x + width <= 1, y + height <= 1)");
    for (int i = 0; i < 4; ++i) o.region[i] = static_cast<float>(r[static_cast<std::size_t>(i)]);
  }

  if (model) {
    if (auto tx = n.find("textures")) tx->fail("a model's textures come from its materials");
    return o;
  }

  // Textures by role (the descriptor table, scenes/technique.cpp).
  if (auto tx = n.find("textures")) {
    if (td.roles.empty()) tx->fail("technique " + tname + " takes no textures");
    std::vector<std::string_view> roles;
    for (TextureRole r : td.roles) roles.push_back(role_name(r));
    tx->expect_object(roles, "the textures of technique " + tname);
    const auto names = keys_of(scene_.textures);
    for (TextureRole r : {TextureRole::Base, TextureRole::Height, TextureRole::Normal, TextureRole::Cube})
      if (auto v = tx->find(role_name(r))) role_texture(o, r) = v->reference(names, "texture");
    if (!o.cube.empty() && scene_.textures.at(o.cube).texture->target() != TextureTarget::CubeMap)
      tx->at("cube").fail("texture \"" + o.cube + "\" is not a cube map");
    for (const std::string* s : {&o.base, &o.height, &o.normal})
      if (!s->empty() && scene_.textures.at(*s).texture->target() != TextureTarget::Texture2D)
        tx->fail("texture \"" + *s + "\" is a cube map; this role needs a 2D texture");
  }
  for (const RoleNeed& r : td.required) {
    const std::string role(role_name(r.role));
    switch (r.need) {
      case Need::FullEmboss:
        if (o.stage != EmbossStage::Full) break;
        [[fallthrough]];
      case Need::Always:
        if (role_texture(o, r.role).empty()) n.fail("technique " + tname + " needs a \"" + role + "\" texture in \"textures\"");
        break;
      case Need::NormalOrHeight:
        if (o.normal.empty() && o.height.empty())
          n.fail("technique " + tname + " needs a \"normal\" texture (or a \"height\" texture to derive it from)");
        break;
    }
  }
  derive_textures(scene_, o);
  return o;
}

}  // namespace ffr::scene_detail
