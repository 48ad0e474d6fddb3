// tests/scenes_model_test.cpp — model files (scenes/model.h): glTF 2.0 and OBJ+MTL.
// 1. Small models written here: node transforms, strips and fans, embedded buffers and images,
//    KHR_texture_transform, refusals (glTF 1.0, required extensions, broken accessors), OBJ
//    smoothing groups and flat normals, MTL textures choosing the technique, scene meshes.
// 2. Debian's assimp-testmodels (/usr/share/assimp/models, installed by .ci/deps): every glTF 2.0
//    and OBJ model there, classified in kAssimpModels below, rendered by `ffraster render` at
//    64x64 in a child process with a time limit each: drawable ones must give a picture that is
//    not flat, invalid ones exit 2 with one located line, unsupported ones the refusal or warning.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scenes/cli.h"
#include "scenes/image_io.h"
#include "scenes/model.h"
#include "scenes/scene.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

std::string b64(const std::vector<std::uint8_t>& d) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  for (std::size_t i = 0; i < d.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{d[i]} << 16) | (i + 1 < d.size() ? std::uint32_t{d[i + 1]} << 8 : 0) | (i + 2 < d.size() ? d[i + 2] : 0);
    s += t[(v >> 18) & 63];
    s += t[(v >> 12) & 63];
    s += i + 1 < d.size() ? t[(v >> 6) & 63] : '=';
    s += i + 2 < d.size() ? t[v & 63] : '=';
  }
  return s;
}

template <class T>
void put(std::vector<std::uint8_t>& b, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  b.insert(b.end(), p, p + sizeof v);
}

// A unit quad in z = 0 (4 positions, normals +z, uvs), as a triangle strip or indexed
// triangles, with a 2x2 base colour texture embedded as a data URI.
std::string quad_gltf(const std::string& extra_node = "", bool strip = false, const std::string& texinfo_ext = "",
                      const std::string& asset = R"({"version": "2.0"})") {
  std::vector<std::uint8_t> b;
  const float pos[] = {-1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0};
  for (float f : pos) put(b, f);
  for (int i = 0; i < 4; ++i) put(b, 0.0f), put(b, 0.0f), put(b, 1.0f);
  const float uv[] = {0, 1, 1, 1, 0, 0, 1, 0};
  for (float f : uv) put(b, f);
  const std::uint16_t idx[] = {0, 1, 2, 2, 1, 3};
  for (auto i : idx) put(b, i);
  Image tex = make_image(2, 2, 3);
  const std::uint8_t px[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  std::copy(std::begin(px), std::end(px), tex.data.begin());
  const std::string png = b64(encode_png(tex));
  std::ostringstream s;
  s << R"({"asset": )" << asset << R"(, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0, "translation": [0.5, 0, 0], "scale": [2, 1, 1])" << extra_node << R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, )"
    << (strip ? R"("mode": 5, "material": 0})" : R"("indices": 3, "material": 0})") << R"(]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "baseColorTexture": {"index": 0)" << texinfo_ext << R"(}}}],
  "textures": [{"source": 0, "sampler": 0}], "samplers": [{"magFilter": 9728, "minFilter": 9728}],
  "images": [{"uri": "data:image/png;base64,)" << png << R"("}],
  "buffers": [{"byteLength": )" << b.size() << R"(, "uri": "data:application/octet-stream;base64,)" << b64(b) << R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32}, {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
  return s.str();
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_gltf(text, "t.gltf", "");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelGltf, IndexedQuadWithNodeTransformAndEmbeddedTexture) {
  const Model m = parse_gltf(quad_gltf(), "t.gltf", "");
  ASSERT_EQ(m.parts.size(), 1u);
  const ModelPart& p = m.parts[0];
  EXPECT_EQ(p.mesh.indices.size(), 6u);
  EXPECT_TRUE(p.has_uvs);
  EXPECT_TRUE(p.has_tangents);
  // glTF's v runs down the image: stored flipped (v = 1 - v).
  EXPECT_EQ(p.mesh.uvs[0], glm::vec2(0, 0));
  EXPECT_EQ(p.mesh.uvs[3], glm::vec2(1, 1));
  EXPECT_EQ(m.bounds_min, glm::vec3(-1.5f, -1, 0));
  EXPECT_EQ(m.bounds_max, glm::vec3(2.5f, 1, 0));
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].image.width, 2);
  std::string why;
  EXPECT_EQ(part_technique(m, p, std::nullopt, why), Technique::Textured);
  EXPECT_EQ(part_technique(m, p, Technique::Emboss, why), Technique::Textured);
  EXPECT_NE(why.find("height map"), std::string::npos);
}

TEST(ModelGltf, StripGivesTheSameTrianglesCounterClockwise) {
  const Model m = parse_gltf(quad_gltf("", true), "t.gltf", "");
  ASSERT_EQ(m.parts.size(), 1u);
  const auto& ix = m.parts[0].mesh.indices;
  ASSERT_EQ(ix.size(), 6u);
  EXPECT_EQ((std::vector<std::uint32_t>(ix.begin(), ix.end())), (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
}

TEST(ModelGltf, MirroringNodeReWindsTriangles) {
  const Model m = parse_gltf(quad_gltf(R"(, "rotation": [0, 0, 0, 1])"), "t.gltf", "");
  const Model mirrored = parse_gltf(std::string(quad_gltf()).replace(quad_gltf().find("[2, 1, 1]"), 9, "[-2, 1, 1]"), "t.gltf", "");
  EXPECT_EQ(m.parts[0].mesh.indices[1], mirrored.parts[0].mesh.indices[2]);
}

TEST(ModelGltf, TextureTransformIsAppliedBeforeTheFlip) {
  const Model m = parse_gltf(quad_gltf("", false, R"(, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "scale": [2, 2]}})"),
                             "t.gltf", "");
  // uv (0, 1) -> (0.5, 2) -> flipped (0.5, -1).
  EXPECT_EQ(m.parts[0].mesh.uvs[0], glm::vec2(0.5f, -1.0f));
}

TEST(ModelGltf, RefusalsAreLocated) {
  EXPECT_NE(error_of(quad_gltf("", false, "", R"({"version": "1.0"})")).find("/asset/version: glTF 1.0 is not supported"), std::string::npos);
  std::string req = quad_gltf();
  req.insert(1, R"("extensionsRequired": ["KHR_draco_mesh_compression"], )");
  EXPECT_NE(error_of(req).find("/extensionsRequired/0: the file requires extension KHR_draco_mesh_compression"), std::string::npos);
  std::string bad = quad_gltf();
  bad.replace(bad.find(R"("count": 6)"), 10, R"("count": 7)");
  EXPECT_NE(error_of(bad).find("t.gltf: /accessors/3: its 7 elements need 14 bytes"), std::string::npos) << error_of(bad);
  std::string cyc = quad_gltf();
  cyc.replace(cyc.find(R"("nodes": [{"mesh": 0,)"), 21, R"("nodes": [{"children": [0], "mesh": 0,)");
  EXPECT_NE(error_of(cyc).find("/nodes/0/children/0: node 0 is its own child"), std::string::npos) << error_of(cyc);
  EXPECT_NE(error_of("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": 3}").find("/meshes: expected an array"), std::string::npos);
  EXPECT_NE(error_of("glTF\x01\0\0\0").find("12-byte header"), std::string::npos);
}

TEST(ModelGltf, PointsAreSkippedWithAWarning) {
  std::string t = quad_gltf();
  const std::string tri = R"("indices": 3, "material": 0})";
  t.replace(t.find(tri), tri.size(), R"("indices": 3, "material": 0}, {"attributes": {"POSITION": 0}, "mode": 0})");
  const Model m = parse_gltf(t, "t.gltf", "");
  EXPECT_EQ(m.parts.size(), 1u);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_NE(m.warnings.back().find("skipped 1 point and line primitive"), std::string::npos);
}

class TempDir {
 public:
  TempDir() : path_(fs::path(testing::TempDir()) / ("ffraster_model_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

bool flat(const Image& img) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < img.data.size(); i += 4)
    colours.insert(std::uint32_t{img.data[i]} | std::uint32_t{img.data[i + 1]} << 8 | std::uint32_t{img.data[i + 2]} << 16);
  return colours.size() < 2;  // one colour: nothing drawn, or drawn the background's colour
}

TEST(ModelObj, SmoothingGroupsAndFlatNormals) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 1\n"
      "s 1\nf 1 2 3\nf 1 3 4\n";
  const Model smooth = parse_obj_model(obj, "", "t.obj", "");
  ASSERT_EQ(smooth.parts.size(), 1u);
  EXPECT_EQ(smooth.parts[0].mesh.positions.size(), 4u);  // shared corners: smooth
  const Model off = parse_obj_model("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 1\ns off\nf 1 2 3\nf 1 3 4\n", "", "t.obj", "");
  EXPECT_EQ(off.parts[0].mesh.positions.size(), 6u);  // s off: flat, corners split
  ModelOptions o;
  o.flat_normals = true;
  const Model flat_opt = parse_obj_model(obj, "", "t.obj", "", o);
  EXPECT_EQ(flat_opt.parts[0].mesh.positions.size(), 6u);
  EXPECT_EQ(flat_opt.parts[0].mesh.normals[0], glm::vec3(0, 0, 1));
}

TEST(ModelObj, MaterialsTexturesAndTechniques) {
  TempDir d;
  Image h = make_image(8, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) h.at(x, y, 0) = static_cast<std::uint8_t>((x * 37 + y * 91) & 255);
  write_png((d.path() / "h.png").string(), h);
  Image base = make_image(8, 8, 3);
  std::fill(base.data.begin(), base.data.end(), std::uint8_t{200});
  write_png((d.path() / "base.png").string(), base);
  d.file("m.mtl", "newmtl bumpy\nKd 0.8 0.6 0.4\nmap_Kd base.png\nmap_bump -bm 2 h.png\nnewmtl plain\nKd 0.2 0.4 0.6\n");
  const std::string obj = d.file("m.obj",
                                 "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                 "usemtl bumpy\nf 1/1 2/2 3/3 4/4\nusemtl plain\nf 1 3 4\n");
  const Model m = load_obj_model(obj);
  ASSERT_EQ(m.parts.size(), 2u);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_FLOAT_EQ(m.materials[0].bump_multiplier, 2.0f);
  EXPECT_EQ(m.materials[0].color, glm::vec4(0.8f, 0.6f, 0.4f, 1.0f));
  std::string why;
  EXPECT_EQ(part_technique(m, m.parts[0], std::nullopt, why), Technique::Dot3);
  EXPECT_EQ(part_technique(m, m.parts[0], Technique::Emboss, why), Technique::Emboss);
  EXPECT_EQ(part_technique(m, m.parts[1], std::nullopt, why), Technique::Gouraud);
  for (const char* t : {"dot3", "emboss", "emboss_combine", "textured", "gouraud"}) {
    const std::string out = (d.path() / (std::string(t) + ".png")).string();
    std::string s_obj = obj, s_out = out, s_t = t;
    char* argv[] = {const_cast<char*>("ffraster"), const_cast<char*>("render"), s_obj.data(), const_cast<char*>("-o"), s_out.data(),
                    const_cast<char*>("--size"), const_cast<char*>("48x48"), const_cast<char*>("--technique"), s_t.data()};
    std::ostringstream so, se;
    ASSERT_EQ(run_cli(9, argv, so, se), 0) << se.str();
    EXPECT_FALSE(flat(read_image(out))) << t;
  }
}

TEST(ModelScene, GltfAndObjMeshesInSceneFiles) {
  TempDir d;
  d.file("q.gltf", quad_gltf());
  d.file("t.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
  const std::string scene = d.file("s.json", R"({"framebuffer": {"width": 32, "height": 32},
    "objects": [{"mesh": {"gltf": "q.gltf"}, "transform": {"scale": 0.4}},
                {"mesh": {"obj": "t.obj", "flat_normals": true}, "technique": "gouraud", "transform": {"translate": [0, 0, 1]}}]})");
  const Scene s = load_scene(scene);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].technique, Technique::Textured);
  EXPECT_FALSE(flat(render(s)));
  const std::string bad = d.file("b.json", R"({"objects": [{"mesh": {"gltf": "q.gltf"}, "textures": {"base": "x"}}]})");
  try {
    (void)load_scene(bad);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where, "/objects/0/textures");
  }
  const std::string missing = d.file("m.json", R"({"objects": [{"mesh": {"gltf": "nope.glb"}}]})");
  try {
    (void)load_scene(missing);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where, "/objects/0/mesh/gltf");
  }
}

// --- assimp-testmodels --------------------------------------------------------------------------

enum class Expect { Draw, DrawWarns, Refused };

struct AssimpModel {
  const char* path;  // under /usr/share/assimp/models
  Expect expect;
  const char* says;  // a substring of stderr: the warning, or the located refusal
};

// Every glTF 2.0 and OBJ model of assimp-testmodels 5.2.5 (and its glTF 1.0 ones), classified.
const AssimpModel kAssimpModels[] = {
    {"OBJ/WusonOBJ.obj", Expect::Draw, ""},
    {"OBJ/box.obj", Expect::DrawWarns, "material [ 'Default' ] not found"},
    {"OBJ/box_UTF16BE.obj", Expect::Refused, "contains a NUL byte"},
    {"OBJ/box_longline.obj", Expect::DrawWarns, "not found in .mtl"},
    {"OBJ/box_mat_with_spaces.obj", Expect::DrawWarns, "not found in .mtl"},
    {"OBJ/box_without_lineending.obj", Expect::DrawWarns, "not found in .mtl"},
    {"OBJ/concave_polygon.obj", Expect::Draw, ""},
    {"OBJ/cube_mtllib_after_g.obj", Expect::DrawWarns, "mtllib cube_mtllib_after_g.mat: no such file"},
    {"OBJ/cube_usemtl.obj", Expect::DrawWarns, "material [ 'mtl3' ] not found"},
    {"OBJ/cube_with_vertexcolors.obj", Expect::Draw, ""},
    {"OBJ/cube_with_vertexcolors_uni.obj", Expect::Draw, ""},
    {"OBJ/empty_mat.obj", Expect::Draw, ""},
    {"OBJ/multiple_spaces.obj", Expect::Draw, ""},
    {"OBJ/number_formats.obj", Expect::Refused, "line 11: '3.1+e2' is not a finite number"},
    {"OBJ/point_cloud.obj", Expect::Refused, "has no faces"},
    {"OBJ/regr01.obj", Expect::Draw, ""},
    {"OBJ/regr_3429812.obj", Expect::Draw, ""},
    {"OBJ/space_in_material_name.obj", Expect::DrawWarns, "not found in .mtl"},
    {"OBJ/spider.obj", Expect::Draw, ""},
    {"OBJ/testline.obj", Expect::Refused, "point and line elements ('p', 'l') are skipped"},
    {"OBJ/testmixed.obj", Expect::DrawWarns, "skipped 12 point and line elements"},
    {"OBJ/testpoints.obj", Expect::Refused, "point and line elements ('p', 'l') are skipped"},
    {"glTF/BoxTextured-glTF-Binary/BoxTextured.glb", Expect::Refused, "GLB header: glTF 1.0 is not supported"},
    {"glTF/BoxTextured-glTF-Embedded/BoxTextured.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF/BoxTextured-glTF-MaterialsCommon/BoxTextured.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF/BoxTextured-glTF/BoxTextured.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF/CesiumMilkTruck/CesiumMilkTruck.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF/IncorrectVertexArrays/Cube_v1.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF/TwoBoxes/TwoBoxes.gltf", Expect::Refused, "/asset/version: glTF 1.0 is not supported"},
    {"glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", Expect::Draw, ""},
    {"glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", Expect::DrawWarns, "4 normals of length 0"},
    {"glTF2/BoxTexcoords-glTF/boxTexcoords.gltf", Expect::Draw, ""},
    {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", Expect::Draw, ""},
    {"glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", Expect::Draw, ""},
    {"glTF2/BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", Expect::DrawWarns, "ignored (not required): KHR_materials_pbrSpecularGlossiness"},
    {"glTF2/BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", Expect::Refused, "/extensionsRequired/0: the file requires extension KHR_technique_webgl"},
    {"glTF2/BoxTextured-glTF/BoxTextured.gltf", Expect::Draw, ""},
    {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", Expect::Refused, "/accessors/2: element 0 is not finite"},
    {"glTF2/ClearCoat-glTF/ClearCoatTest.gltf", Expect::DrawWarns, "ignored (not required): KHR_materials_clearcoat"},
    {"glTF2/IncorrectVertexArrays/Cube.gltf", Expect::Refused, "/meshes/1/primitives/0/attributes/POSITION: 35 vertices for TRIANGLES"},
    {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", Expect::Refused, "/accessors/0: index 65535 (element 0) is past the vertex count"},
    {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", Expect::Refused, "/accessors/0: index 255 (element 0) is past the vertex count"},
    {"glTF2/MissingBin/BoxTextured.gltf", Expect::Refused, "/buffers/0/uri: cannot read buffer \"BoxTextured0.bin\""},
    {"glTF2/RecursiveNodes/RecursiveNodes.gltf", Expect::Refused, "/nodes/0/children: node 0 is in a cycle"},
    {"glTF2/SchemaFailures/sceneWrongType.gltf", Expect::Refused, "/scene: expected the index of a scene, got a string"},
    {"glTF2/TestNoRootNode/NoScene.gltf", Expect::Refused, "/scene: scene 0 does not exist"},
    {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", Expect::Refused, "has nothing ffraster can draw"},
    {"glTF2/cameras/Cameras.gltf", Expect::Draw, ""},
    {"glTF2/draco/2CylinderEngine.gltf", Expect::Refused, "/extensionsRequired/0: the file requires extension KHR_draco_mesh_compression"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_07.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_08.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_10.gltf", Expect::Refused, "skipped 1 point and line primitive"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_11.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_13.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_14.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_15.gltf", Expect::Draw, ""},
    {"glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", Expect::DrawWarns, "morph targets are drawn in the base shape"},
    {"glTF2/issue_3269/texcoord_crash.gltf", Expect::DrawWarns, "reads TEXCOORD_0, which the primitive does not have"},
    {"glTF2/simple_skin/simple_skin.gltf", Expect::DrawWarns, "skins are drawn in the bind pose"},
    {"glTF2/textureTransform/TextureTransformTest.gltf", Expect::Draw, ""},
    {"glTF2/wrongTypes/badArray.gltf", Expect::Refused, "/meshes/0/primitives: expected an array of primitives, got an object"},
    {"glTF2/wrongTypes/badExtension.gltf", Expect::Refused, "/extensions/KHR_texture_transform: expected a KHR_texture_transform object"},
    {"glTF2/wrongTypes/badNumber.gltf", Expect::Refused, "/materials/0/normalTexture: missing key \"index\""},
    {"glTF2/wrongTypes/badObject.gltf", Expect::Refused, "/materials/0/pbrMetallicRoughness: expected an object, got an array"},
    {"glTF2/wrongTypes/badString.gltf", Expect::Refused, "/scenes/0/name: expected a string, got the number 42"},
    {"glTF2/wrongTypes/badUint.gltf", Expect::Refused, "/baseColorTexture/index: expected an integer in [0, 2147483648], got -1"},
};

constexpr const char* kAssimpRoot = "/usr/share/assimp/models";

struct ChildResult {
  int status = -1;  // exit code, or -signal, or -1000 for the time limit
  double seconds = 0;
  std::string err;
};

// Runs `ffraster render FILE -o OUT --size 64x64 --threads 1` in a forked child (run_cli), with
// a wall-clock limit: a crash or hang in one model fails that model, not the test program.
ChildResult render_in_child(const std::string& file, const std::string& out, const std::string& err_file, double limit_s) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::ostringstream so, se;
    std::string f = file, o = out;
    char* argv[] = {const_cast<char*>("ffraster"), const_cast<char*>("render"), f.data(), const_cast<char*>("-o"), o.data(),
                    const_cast<char*>("--size"), const_cast<char*>("64x64"), const_cast<char*>("--threads"), const_cast<char*>("1")};
    const int rc = run_cli(9, argv, so, se);
    std::ofstream(err_file) << se.str();
    std::_Exit(rc);
  }
  ChildResult r;
  int status = 0;
  while (true) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (w == pid) break;
    if (r.seconds > limit_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.status = -1000;
      return r;
    }
    ::usleep(2000);
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

TEST(ModelAssimp, EveryModelIsClassifiedAndBehaves) {
  if (!fs::is_directory(kAssimpRoot)) GTEST_SKIP() << kAssimpRoot << " is missing (Debian's assimp-testmodels; .ci/deps installs it)";
  // Every model file of the folders is in the table.
  std::set<std::string> listed;
  for (const auto& m : kAssimpModels) listed.insert(m.path);
  for (const char* folder : {"glTF2", "OBJ", "glTF"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(kAssimpRoot) / folder)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".gltf" && ext != ".glb" && ext != ".obj") continue;
      const std::string rel = fs::relative(e.path(), kAssimpRoot).string();
      EXPECT_TRUE(listed.contains(rel)) << rel << " is not classified in kAssimpModels";
    }
  TempDir d;
  double total = 0;
  std::ostringstream table;
  for (const auto& m : kAssimpModels) {
    const std::string file = (fs::path(kAssimpRoot) / m.path).string();
    if (!fs::exists(file)) {
      ADD_FAILURE() << m.path << " is listed but missing";
      continue;
    }
    const std::string out = (d.path() / "out.png").string();
    std::error_code ec;
    fs::remove(out, ec);
    const ChildResult r = render_in_child(file, out, (d.path() / "err.txt").string(), 20.0);
    total += r.seconds;
    table << m.path << "\t" << r.status << "\t" << r.seconds << "\n";
    ASSERT_NE(r.status, -1000) << m.path << ": over the time limit";
    ASSERT_GE(r.status, 0) << m.path << ": killed by signal " << -r.status;
    if (m.expect == Expect::Refused) {
      EXPECT_EQ(r.status, 2) << m.path << ": " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << m.path << ": not one line: " << r.err;
      EXPECT_NE(r.err.find("ffraster: " + file + ": "), std::string::npos) << m.path << ": " << r.err;
      EXPECT_NE(r.err.find(m.says), std::string::npos) << m.path << ": " << r.err;
      EXPECT_FALSE(fs::exists(out)) << m.path;
    } else {
      EXPECT_EQ(r.status, 0) << m.path << ": " << r.err;
      if (r.status != 0) continue;
      EXPECT_FALSE(flat(read_image(out))) << m.path << ": the picture is flat";
      if (m.expect == Expect::Draw) {
        EXPECT_EQ(r.err, "") << m.path;
      } else {
        EXPECT_NE(r.err.find(std::string("ffraster: warning: ") + file + ": "), std::string::npos) << m.path << ": " << r.err;
      }
      if (m.expect == Expect::DrawWarns) {
        EXPECT_NE(r.err.find(m.says), std::string::npos) << m.path << ": " << r.err;
      }
    }
  }
  std::cout << table.str() << "total " << total << " s\n";
}

}  // namespace
}  // namespace ffr
