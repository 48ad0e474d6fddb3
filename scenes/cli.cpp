// scenes/cli.cpp — the ffraster command line (CLI11) as a library function, so that the program
// (scenes/main.cpp) and the tests run the same code.
//   ffraster render [SCENE.json] -o OUT.png [--size WxH] [--threads N] [--trace-pixel X,Y]
//                   [--frames N] [--frame-range A:B] [--limit NAME=VALUE]...
//   ffraster figures -o DIR
//   ffraster quality -o DIR [--size N] [--threads N]
//   ffraster normalmap HEIGHT.png -o NORMALS.png [--strength S] [--gradient G] [--edges E]
//   ffraster texture NAME -o OUT.png [--size N|WxH] [--face F] ...   (a built-in generated texture)
//   ffraster --help | --version
// Exit status: 0 success; 2 bad input or usage (the message names the file and the place);
// 1 internal failure. Every output is written atomically (scenes/image_io.h write_png).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "scenes/cli.h"

#include "raster/fixed.h"

#include "scenes/default_scene.h"
#include "scenes/drawing.h"
#include "scenes/model.h"
#include "scenes/normalmap.h"
#include "scenes/quality.h"
#include "scenes/quality_charts.h"
#include "scenes/scene.h"
#include "scenes/scene_json.h"
#include "scenes/scene_names.h"
#include "scenes/texgen.h"

namespace ffr {

namespace {

// A usage error: exit 2 with "ffraster: OPTION: message".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Errors are one line: a message from a library (OpenImageIO, the C++ runtime) that spans
// several has its line breaks joined with "; " and trailing blanks dropped.
std::string one_line(std::string_view message) {
  std::string s;
  for (char c : message) {
    if (c == '\r') continue;
    if (c == '\n') {
      while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
      if (!s.empty() && !s.ends_with("; ")) s += "; ";
      continue;
    }
    s += c;
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == ';')) s.pop_back();
  return s;
}

// "ffraster 0.1 (git 1a2b3c4)": CMake's PROJECT_VERSION and, when the source was a git work
// tree at configure time, the commit it was configured at (scenes/CMakeLists.txt).
std::string version_string() {
#ifdef FFRASTER_VERSION
  std::string v = "ffraster " FFRASTER_VERSION;
#else
  std::string v = "ffraster (unknown version)";
#endif
#ifdef FFRASTER_GIT_COMMIT
  if (std::string_view(FFRASTER_GIT_COMMIT).size() > 0) v += " (git " FFRASTER_GIT_COMMIT ")";
#endif
  return v;
}

bool ends_with_png(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

void check_png_output(const std::string& path) {
  if (path.empty()) throw UsageError("-o: give the output file");
  if (!ends_with_png(path)) throw UsageError("-o " + path + ": the output is a PNG; give a name ending in .png");
  // Fail before rendering, not after: the folder must exist (write_png still reports any
  // other failure, atomically).
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw UsageError("-o " + path + ": the folder " + dir.string() + " does not exist");
}

// "WxH" -> (W, H), within the limits.
std::pair<int, int> parse_size(const std::string& s, const SceneLimits& limits) {
  static const std::regex re(R"((\d{1,9})[xX](\d{1,9}))");
  std::smatch m;
  if (!std::regex_match(s, m, re)) throw UsageError("--size " + s + ": expected WIDTHxHEIGHT, e.g. 1024x512");
  const std::int64_t w = std::stoll(m[1]), h = std::stoll(m[2]);
  if (w < 1 || h < 1) throw UsageError("--size " + s + ": width and height must be at least 1");
  // The hint names only what --limit accepts: framebuffer_side at most raster's maximum, and
  // the exact values this size needs.
  const std::int64_t side = std::max(w, h);
  if (side > kMaxFramebufferSize)
    throw UsageError("--size " + s + ": a side can be at most " + std::to_string(kMaxFramebufferSize) +
                     " pixels (raster's fixed-point budget; no --limit raises it)");
  std::vector<std::string> raise;
  if (side > limits.max_framebuffer_side) raise.push_back("--limit framebuffer_side=" + std::to_string(side));
  if (w * h > limits.max_framebuffer_pixels) raise.push_back("--limit framebuffer_pixels=" + std::to_string(w * h));
  if (!raise.empty())
    throw UsageError("--size " + s + ": over the limits (side " + std::to_string(limits.max_framebuffer_side) + ", pixels " +
                     std::to_string(limits.max_framebuffer_pixels) + "); to allow it, add " +
                     (raise.size() == 1 ? raise[0] : raise[0] + " " + raise[1]));
  return {static_cast<int>(w), static_cast<int>(h)};
}

TracePixel parse_trace_pixel(const std::string& s) {
  static const std::regex re(R"((\d{1,9}),(\d{1,9}))");
  std::smatch m;
  if (!std::regex_match(s, m, re)) throw UsageError("--trace-pixel " + s + ": expected X,Y (image coordinates, 0,0 at the top left)");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

std::pair<int, int> parse_range(const std::string& s, int frames) {
  static const std::regex re(R"((\d{1,9}):(\d{1,9}))");
  std::smatch m;
  if (!std::regex_match(s, m, re)) throw UsageError("--frame-range " + s + ": expected A:B (frames A to B-1, counted from 0)");
  const int a = std::stoi(m[1]), b = std::stoi(m[2]);
  if (a >= b || b > frames)
    throw UsageError("--frame-range " + s + ": needs 0 <= A < B <= " + std::to_string(frames) + " (the --frames count)");
  return {a, b};
}

// An output name as a pattern: "%%" is a literal "%" (always, with or without --frames), and
// with --frames one printf-style frame number conversion (%d, %4d, %04d) is replaced by the
// frame number; without one, _NNNN goes before the extension (out.png -> out_0007.png). Any
// other "%" is an error, and so is a conversion without --frames.
class FramePattern {
 public:
  FramePattern(const std::string& out, bool frames) {
    std::string* part = &before_;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i] != '%') {
        *part += out[i];
        continue;
      }
      if (i + 1 < out.size() && out[i + 1] == '%') {
        *part += '%';
        ++i;
        continue;
      }
      std::size_t j = i + 1;
      const bool zero = j < out.size() && out[j] == '0';
      if (zero) ++j;
      int width = 0, digits = 0;
      while (j < out.size() && digits < 2 && std::isdigit(static_cast<unsigned char>(out[j])) != 0) width = width * 10 + (out[j++] - '0'), ++digits;
      if (j >= out.size() || out[j] != 'd')
        throw UsageError("-o " + out + ": a % in the name must be a frame number conversion such as %d or %04d (%% for a literal %)");
      if (conversions_++ == 0) {
        zero_ = zero;
        width_ = width;
      }
      part = &after_;
      i = j;
    }
    if (conversions_ > 1) throw UsageError("-o " + out + ": give one frame number conversion, not " + std::to_string(conversions_));
    if (conversions_ == 1 && !frames)
      throw UsageError("-o " + out + ": a frame number conversion needs --frames N (%% for a literal %)");
  }

  // The name of a single render (no --frames).
  const std::string& name() const { return before_; }

  std::string name(int frame) const {
    char num[32];
    if (conversions_ == 1) {
      std::snprintf(num, sizeof num, zero_ ? "%0*d" : "%*d", width_, frame);
      return before_ + num + after_;
    }
    const std::filesystem::path p(before_);
    std::snprintf(num, sizeof num, "_%04d", frame);
    return (p.parent_path() / (p.stem().string() + num + p.extension().string())).string();
  }

 private:
  std::string before_, after_;  // the literal text around the conversion, %% already a %
  int conversions_ = 0, width_ = 0;
  bool zero_ = false;
};

void progress(int done, int total, bool tty) {
  if (!tty) return;
  constexpr int kWidth = 40;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\r[%s%s] %d/%d frames", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

struct RenderArgs {
  std::string scene, out, size, trace, range, technique;
  bool flat_normals = false;
  int threads = 0, frames = 0;
  bool frames_given = false;  // --frames N was given (then N must be 1 or more)
  std::vector<std::string> limits;
};

SceneLimits parse_limits(const std::vector<std::string>& items) {
  SceneLimits l;
  for (const std::string& s : items)
    if (std::string why = l.set(s); !why.empty()) throw UsageError("--limit " + s + ": " + why);
  return l;
}

// --technique NAME for a model file.
std::optional<Technique> parse_technique(const RenderArgs& a) {
  const bool model = !a.scene.empty() && !model_format(a.scene).empty();
  if (!a.technique.empty() && !model) throw UsageError("--technique " + a.technique + ": applies to model files (.gltf, .glb, .obj), not scene files");
  if (a.flat_normals && (!model || model_format(a.scene) != ".obj")) throw UsageError("--flat-normals: applies to OBJ model files");
  if (a.technique.empty()) return std::nullopt;
  std::vector<std::string_view> names;
  for (const auto& n : names::table<Technique>()) {
    if (n.name == a.technique) return n.value;
    names.push_back(n.name);
  }
  throw UsageError("--technique " + a.technique + ": unknown technique" + sj::did_you_mean(a.technique, names) + " (expected " +
                   sj::join_or(names) + ")");
}

int cmd_render(const RenderArgs& a, std::ostream& out, std::ostream& err) {
  const SceneLimits limits = parse_limits(a.limits);
  const FramePattern pattern(a.out, a.frames_given);
  check_png_output(a.out.empty() ? a.out : a.frames_given ? pattern.name(0) : pattern.name());
  RenderOptions options;
  if (!a.size.empty()) std::tie(options.width, options.height) = parse_size(a.size, limits);
  if (a.threads < 0) throw UsageError("--threads " + std::to_string(a.threads) + ": expected 0 (all cores) or more");
  options.threads = a.threads;
  if (!a.trace.empty()) {
    options.trace = parse_trace_pixel(a.trace);
    options.trace_out = &out;
  }
  if (a.frames_given && (a.frames < 1 || a.frames > limits.max_frames))
    throw UsageError("--frames " + std::to_string(a.frames) + ": expected 1.." + std::to_string(limits.max_frames));
  if (!a.range.empty() && !a.frames_given) throw UsageError("--frame-range needs --frames N");

  const std::optional<Technique> technique = parse_technique(a);
  Scene scene = a.scene.empty()                   ? default_scene(limits)
                : !model_format(a.scene).empty() ? model_scene(a.scene, technique, limits, a.flat_normals)
                                                  : load_scene(a.scene, limits);
  for (const std::string& w : scene.warnings) err << "ffraster: warning: " << w << "\n";

  if (!a.frames_given) {
    write_png(pattern.name(), render(scene, options, limits));
    return 0;
  }
  if (!scene.animated()) {
    if (scene.objects.empty())
      throw SceneError(scene.file, "", "--frames animates a light orbit or an object spin; this scene has only passes");
    // Nothing animates: orbit the light once around the camera's up axis through its target.
    Light l = scene.light.value_or(Light{});
    l.orbit = Orbit{scene.camera.up, scene.camera.target, 1.0, 0.0};
    scene.light = l;
  }
  auto [first, last] = a.range.empty() ? std::pair{0, a.frames} : parse_range(a.range, a.frames);
  const bool tty = isatty(fileno(stderr)) != 0;
  for (int i = first; i < last; ++i) {
    progress(i - first, last - first, tty);
    options.time = static_cast<double>(i) / a.frames;
    if (options.trace) out << "frame " << i << " of " << a.frames << "\n";
    try {
      write_png(pattern.name(i), render(scene, options, limits));
    } catch (...) {
      if (tty) std::fputc('\n', stderr);  // end the progress line before the message
      throw;
    }
  }
  progress(last - first, last - first, tty);
  return 0;
}

// The output folder of figures and quality: created if missing; refused (exit 2, naming it)
// when it cannot be created or written, before any work is done.
void make_output_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError("-o: give the output folder");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw SceneError(dir, "", "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw SceneError(dir, "", "the output folder is not writable");
}

int cmd_figures(const std::string& dir, int threads, std::ostream& out) {
  namespace fs = std::filesystem;
  make_output_folder(dir);
  RenderOptions options;
  options.threads = threads;
  for (const Figure& f : figures()) {
    const std::string path = (fs::path(dir) / f.file_name).string();
    write_png(path, render(figure_scene(f), options));
    out << path << "  " << f.caption << "\n";
  }
  return 0;
}

int cmd_quality(const std::string& dir, int size, int threads, std::ostream& out) {
  namespace fs = std::filesystem;
  if (size < 64 || size > 4096) throw UsageError("--size " + std::to_string(size) + ": expected a side of 64..4096 pixels");
  if (threads < 0) throw UsageError("--threads " + std::to_string(threads) + ": expected 0 (all cores) or more");
  make_output_folder(dir);
  // A missing font or OpenImageIO module fails now, not after the measurements.
  chart_font();
  check_can_draw();
  const auto start = std::chrono::steady_clock::now();
  QualityOptions o;
  o.size = size;
  o.threads = threads;
  const QualityReport report = measure_quality(o);
  const Image charts[] = {psnr_chart(report), shift_chart(report), comparison_figure(report)};
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string json = quality_json(report, seconds);
  const std::string names[] = {"quality_psnr.png", "quality_shift.png", "quality_figure.png"};
  const std::string captions[] = {"PSNR against light elevation, one line per technique", "emboss PSNR against the shift",
                                  "reference, techniques and difference heat maps at a grazing and a steep light"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = (fs::path(dir) / names[i]).string();
    write_png(path, charts[i]);
    out << path << "  " << captions[i] << "\n";
  }
  const std::string path = (fs::path(dir) / "quality.json").string();
  write_file_atomic(path, std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()));
  out << path << "  every record (technique x light, emboss shifts); " << report.records.size() + report.shifts.size()
      << " measurements in " << static_cast<int>(std::lround(seconds)) << " s\n";
  return 0;
}

NormalMapOptions normal_map_options(double strength, const std::string& gradient, const std::string& edges) {
  NormalMapOptions o;
  o.strength = strength;
  if (!std::isfinite(strength)) throw UsageError("--strength: expected a finite number");
  if (gradient == "sobel")
    o.gradient = HeightGradient::Sobel;
  else if (gradient != "central_difference")
    throw UsageError("--gradient " + gradient + ": expected central_difference or sobel");
  if (edges == "clamp")
    o.edges = HeightEdges::Clamp;
  else if (edges != "wrap")
    throw UsageError("--edges " + edges + ": expected wrap or clamp");
  return o;
}

int cmd_normalmap(const std::string& in, const std::string& out, double strength, const std::string& gradient, const std::string& edges) {
  check_png_output(out);
  const NormalMapOptions o = normal_map_options(strength, gradient, edges);
  const Image height = read_image(in);
  write_png(out, height_to_normal_map(height, o));
  return 0;
}

// `ffraster texture NAME -o FILE`: the built-in generated textures (scenes/texgen.h) as PNGs.
// PATTERN is the colour image (RGB), PATTERN_height its height map (grey), PATTERN_normal the
// normal map `ffraster normalmap` makes of the height map; normalization_cube one face (RGB)
// of the normalisation cube map, in the row order a scene's "faces" file is read in.
struct TextureArgs {
  std::string name, out, size, face, rounding = "truncate", gradient = "central_difference", edges = "wrap";
  std::int64_t columns = 0, rows = 0, octaves = 0, seed = 0;
  double strength = 1.0;
  std::vector<std::string> given;  // the options given, for "applies only to" errors
};

constexpr std::string_view kCubeName = "normalization_cube";
constexpr std::string_view kFaceNames[] = {"+x", "-x", "+y", "-y", "+z", "-z"};

std::vector<std::string> texture_names() {
  std::vector<std::string> names;
  for (Pattern p : {Pattern::Bricks, Pattern::Tiles, Pattern::Checker, Pattern::Noise})
    for (const char* suffix : {"", "_height", "_normal"}) names.push_back(std::string(pattern_name(p)) + suffix);
  names.emplace_back(kCubeName);
  return names;
}

int cmd_texture(const TextureArgs& a) {
  const std::vector<std::string> all = texture_names();
  std::vector<std::string_view> views(all.begin(), all.end());
  if (std::find(all.begin(), all.end(), a.name) == all.end())
    throw UsageError("unknown texture '" + a.name + "'" + sj::did_you_mean(a.name, views) + " (textures: " + sj::join_or(views) + ")");
  check_png_output(a.out);
  const bool cube = a.name == kCubeName;
  const std::string_view suffix = cube ? "" : a.name.ends_with("_height") ? "_height" : a.name.ends_with("_normal") ? "_normal" : "";
  auto given = [&](std::string_view option) { return std::find(a.given.begin(), a.given.end(), option) != a.given.end(); };
  auto refuse = [&](std::initializer_list<const char*> options, const std::string& applies) {
    for (const char* o : options)
      if (given(o)) throw UsageError(std::string(o) + ": applies only to " + applies + ", not to " + a.name);
  };
  if (!cube) refuse({"--face", "--rounding"}, std::string(kCubeName));
  if (cube) refuse({"--columns", "--rows", "--octaves", "--seed"}, "bricks, tiles, checker and noise");
  if (suffix != "_normal") refuse({"--strength", "--gradient", "--edges"}, "the *_normal textures");

  // --size N or WxH: 256 by default, the cube map's faces 64 (square).
  std::int64_t w = cube ? 64 : 256, h = w;
  if (!a.size.empty()) {
    static const std::regex re(R"((\d{1,9})(?:[xX](\d{1,9}))?)");
    std::smatch m;
    if (!std::regex_match(a.size, m, re)) throw UsageError("--size " + a.size + ": expected N or WIDTHxHEIGHT, e.g. 256 or 512x256");
    w = std::stoll(m[1]);
    h = m[2].matched ? std::stoll(m[2]) : w;
    const std::int64_t most = cube ? 4096 : kMaxTextureSize;
    if (w < 1 || h < 1 || w > most || h > most)
      throw UsageError("--size " + a.size + ": expected sides of 1.." + std::to_string(most) + " texels");
    if (cube && w != h) throw UsageError("--size " + a.size + ": a cube map's faces are square; give one side");
  }

  Image img;
  if (cube) {
    if (a.face.empty()) throw UsageError("normalization_cube is a cube map: give the face to write, --face +x, -x, +y, -y, +z or -z");
    const auto f = std::find(std::begin(kFaceNames), std::end(kFaceNames), a.face);
    if (f == std::end(kFaceNames))
      throw UsageError("--face " + a.face + ": expected " + sj::join_or(kFaceNames) + sj::did_you_mean(a.face, kFaceNames));
    CubeMapRounding rounding = CubeMapRounding::Truncate;
    if (a.rounding == "nearest")
      rounding = CubeMapRounding::Nearest;
    else if (a.rounding != "truncate")
      throw UsageError("--rounding " + a.rounding + ": expected truncate or nearest");
    const auto faces = normalization_cube_map(static_cast<int>(w), rounding);
    const Image rgba = image_from_teximage(faces[static_cast<std::size_t>(f - std::begin(kFaceNames))]);
    img = make_image(rgba.width, rgba.height, 3);
    for (std::size_t i = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; i < n; ++i)
      for (std::size_t c = 0; c < 3; ++c) img.data[i * 3 + c] = rgba.data[i * 4 + c];
  } else {
    const Pattern p = *pattern_from_name(std::string_view(a.name).substr(0, a.name.size() - suffix.size()));
    PatternParams params = default_params(p);
    auto param = [&](const char* option, std::int64_t v, std::int64_t lo, std::int64_t hi, auto& field) {
      if (!given(option)) return;
      if (v < lo || v > hi)
        throw UsageError(std::string(option) + " " + std::to_string(v) + ": expected " + std::to_string(lo) + ".." + std::to_string(hi));
      field = static_cast<std::remove_reference_t<decltype(field)>>(v);
    };
    param("--columns", a.columns, 1, w, params.columns);
    param("--rows", a.rows, 1, h, params.rows);
    param("--octaves", a.octaves, 1, 16, params.octaves);
    param("--seed", a.seed, 0, 0xFFFFFFFFll, params.seed);
    const NormalMapOptions nm = normal_map_options(a.strength, a.gradient, a.edges);
    ImageLimits limits;  // 16384 x 16384, the --size bounds
    GeneratedTexture t = generate_texture(p, static_cast<int>(w), static_cast<int>(h), params, limits);
    img = suffix.empty() ? std::move(t.color) : suffix == "_height" ? std::move(t.height) : height_to_normal_map(t.height, nm);
  }
  write_png(a.out, img);
  return 0;
}

std::string texture_help() {
  std::string h = "The texture to write:";
  for (const std::string& n : texture_names()) h += " " + n;
  return h + ". PATTERN is the colour image (RGB), PATTERN_height its height map (grey, 255 = high), PATTERN_normal\n"
             "the normal map of that height map (as normalmap makes it), normalization_cube one face (--face) of the\n"
             "normalisation cube map of the dot3_cubemap technique";
}

int run(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"ffraster: a CPU rasterizer of the OpenGL 1.3-1.5 fixed-function multitexture pipeline, bit-exact at 8 bits,\n"
               "with the emboss and DOT3 bump-mapping techniques. Scene files: scenes/README.md."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every command");
  app.set_version_flag("--version", version_string(), "Print the version (and the git commit built) and exit");

  RenderArgs ra;
  CLI::App* render_cmd = app.add_subcommand("render", "Render a scene file (or the built-in default scene) to PNG");
  render_cmd->add_option("scene", ra.scene,
                         "Scene file (JSON) or model file (.gltf, .glb, .obj); without one, the default scene (the article's figure 9)");
  render_cmd->add_option("--technique", ra.technique,
                         "Model files: draw every part with this technique where its material allows (default: dot3 where there is a normal "
                         "or height map, textured where there is a base texture, else gouraud)");
  render_cmd->add_flag("--flat-normals", ra.flat_normals, "OBJ model files: one normal per face (ignoring vn and smoothing groups)");
  render_cmd->add_option("-o,--output", ra.out, "Output PNG; with --frames a pattern such as out_%04d.png, or OUT.png -> OUT_0000.png")->required();
  render_cmd->add_option("--size", ra.size, "Framebuffer size WIDTHxHEIGHT, overriding the scene's");
  render_cmd->add_option("--threads", ra.threads, "Threads (0: all cores); the image is the same for every count");
  render_cmd->add_option("--trace-pixel", ra.trace, "Print every fragment reaching pixel X,Y (0,0 top left) in every pass");
  render_cmd->add_option("--frames", ra.frames, "Render N frames of one light orbit (or the scene's spins) to numbered PNGs");
  render_cmd->add_option("--frame-range", ra.range, "With --frames N: render only frames A..B-1");
  render_cmd->add_option("--limit", ra.limits,
                         "Raise a resource limit, NAME=VALUE (repeatable). Names and defaults:\n" + SceneLimits{}.describe())
      ->type_name("NAME=VALUE")
      ->type_size(1)
      ->expected(1)  // one NAME=VALUE per --limit: `--limit a=1 scene.json` keeps scene.json
      ->allow_extra_args(false)
      ->take_all();

  std::string fig_dir;
  int fig_threads = 0;
  CLI::App* figures_cmd = app.add_subcommand("figures", "Write the article's figures 1-9 as PNGs into a folder");
  figures_cmd->add_option("-o,--output", fig_dir, "Output folder (created if missing)")->required();
  figures_cmd->add_option("--threads", fig_threads, "Threads (0: all cores)");

  std::string q_dir;
  int q_size = 512, q_threads = 0;
  CLI::App* quality_cmd = app.add_subcommand("quality", "Measure each bump-mapping technique against a per-pixel reference: "
                                                         "quality.json and charts into a folder");
  quality_cmd->add_option("-o,--output", q_dir, "Output folder (created if missing)")->required();
  quality_cmd->add_option("--size", q_size, "Framebuffer side in pixels (square), default 512");
  quality_cmd->add_option("--threads", q_threads, "Threads (0: all cores)");

  std::string nm_in, nm_out, nm_gradient = "central_difference", nm_edges = "wrap";
  double nm_strength = 1.0;
  CLI::App* nm_cmd = app.add_subcommand("normalmap", "Compute a normal map (RGB PNG) from a height map (first channel)");
  nm_cmd->add_option("height", nm_in, "Height map image (.png, or .jpg, .tif, .exr, ... through OpenImageIO)")->required();
  nm_cmd->add_option("-o,--output", nm_out, "Output normal map PNG")->required();
  nm_cmd->add_option("--strength", nm_strength, "Slope scale: at 1 a full-range rise over one texel tilts the normal 45 degrees");
  nm_cmd->add_option("--gradient", nm_gradient, "central_difference or sobel");
  nm_cmd->add_option("--edges", nm_edges, "wrap (tiling textures) or clamp");

  TextureArgs ta;
  CLI::App* tex_cmd = app.add_subcommand("texture", "Write a built-in generated texture (the scenes' generators) as a PNG");
  tex_cmd->add_option("name", ta.name, texture_help())->required();
  tex_cmd->add_option("-o,--output", ta.out, "Output PNG")->required();
  tex_cmd->add_option("--size", ta.size, "N or WIDTHxHEIGHT texels; default 256, normalization_cube 64 (square)");
  tex_cmd->add_option("--columns", ta.columns, "Pattern columns (bricks 4, tiles 4, checker 8, noise: lattice cells 4)");
  tex_cmd->add_option("--rows", ta.rows, "Pattern rows (bricks 8, tiles 4, checker 8)");
  tex_cmd->add_option("--octaves", ta.octaves, "Noise octaves, 1..16 (4)");
  tex_cmd->add_option("--seed", ta.seed, "Colour variation and noise lattice seed (1)");
  tex_cmd->add_option("--strength", ta.strength, "*_normal: the normal map's strength, as for normalmap (1)");
  tex_cmd->add_option("--gradient", ta.gradient, "*_normal: central_difference or sobel");
  tex_cmd->add_option("--edges", ta.edges, "*_normal: wrap or clamp");
  tex_cmd->add_option("--face", ta.face, "normalization_cube: the face to write, +x, -x, +y, -y, +z or -z");
  tex_cmd->add_option("--rounding", ta.rounding, "normalization_cube: truncate (Paul's Projects, default) or nearest");

  // The command is the first word that is not an option (the program has no option that takes
  // a value): name it when it is unknown, and say which there are.
  const std::vector<CLI::App*> commands = {render_cmd, figures_cmd, quality_cmd, nm_cmd, tex_cmd};
  std::vector<std::string> command_names;
  for (const CLI::App* c : commands) command_names.push_back(c->get_name());
  const std::vector<std::string_view> command_views(command_names.begin(), command_names.end());
  const std::string command_list = sj::join_or(command_views);
  bool asks = false;  // --help, --help-all or --version: CLI11 answers even without a command
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "-h" || word == "--help" || word == "--help-all" || word == "--version") asks = true;
    if (word.empty() || word[0] == '-') continue;
    if (std::find(command_names.begin(), command_names.end(), word) == command_names.end())
      throw UsageError("unknown command '" + word + "'" + sj::did_you_mean(word, command_views) + " (commands: " + command_list +
                       "; ffraster --help)");
    break;
  }
  if (!asks && std::none_of(argv + 1, argv + argc, [](const char* w) { return w[0] != '-' && w[0] != '\0'; }))
    throw UsageError("give a command: " + command_list + " (ffraster --help)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error, with where to find the usage.
    std::string help = "ffraster --help";
    for (const CLI::App* c : commands)
      if (c->parsed()) help = "ffraster " + c->get_name() + " --help";
    throw UsageError(std::string(e.what()) + " (" + help + ")");
  }

  ra.frames_given = render_cmd->get_option("--frames")->count() > 0;
  for (const CLI::Option* o : tex_cmd->get_options())
    if (o->count() > 0) ta.given.push_back(o->get_name());

  if (*render_cmd) return cmd_render(ra, out, err);
  if (*figures_cmd) return cmd_figures(fig_dir, fig_threads, out);
  if (*quality_cmd) return cmd_quality(q_dir, q_size, q_threads, out);
  if (*tex_cmd) return cmd_texture(ta);
  return cmd_normalmap(nm_in, nm_out, nm_strength, nm_gradient, nm_edges);
}

}  // namespace

int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  try {
    return run(argc, argv, out, err);
  } catch (const UsageError& e) {
    err << "ffraster: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const SceneError& e) {
    err << "ffraster: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "ffraster: internal error: " << one_line(e.what()) << "\n";
    return 1;
  } catch (...) {
    err << "ffraster: internal error\n";
    return 1;
  }
}

}  // namespace ffr
