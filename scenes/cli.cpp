// scenes/cli.cpp — the ffraster command line (CLI11) as a library function, so that the program
// (scenes/main.cpp) and the tests run the same code.
//   ffraster render [SCENE.json] -o OUT.png [--size WxH] [--threads N] [--trace-pixel X,Y]
//                   [--frames N] [--frame-range A:B] [--limit NAME=VALUE]...
//   ffraster figures -o DIR
//   ffraster quality -o DIR [--size N] [--threads N]
//   ffraster normalmap HEIGHT.png -o NORMALS.png [--strength S] [--gradient G] [--edges E]
// Exit status: 0 success; 2 bad input or usage (the message names the file and the place);
// 1 internal failure. Every output is written atomically (scenes/image_io.h write_png).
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

#include "scenes/default_scene.h"
#include "scenes/model.h"
#include "scenes/normalmap.h"
#include "scenes/quality.h"
#include "scenes/quality_charts.h"
#include "scenes/scene.h"
#include "scenes/scene_json.h"
#include "scenes/scene_names.h"

namespace ffr {

namespace {

// A usage error found after CLI11's parse: exit 2 with "ffraster: OPTION: message".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
  if (w > limits.max_framebuffer_side || h > limits.max_framebuffer_side || w * h > limits.max_framebuffer_pixels)
    throw UsageError("--size " + s + ": over the limits (side " + std::to_string(limits.max_framebuffer_side) + ", pixels " +
                     std::to_string(limits.max_framebuffer_pixels) + "; raise them with --limit framebuffer_side=N or framebuffer_pixels=N)");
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

// The file name of frame i: OUT with a printf-style %d (e.g. out_%04d.png), else OUT's stem
// with _NNNN before the extension (out.png -> out_0007.png).
class FramePattern {
 public:
  explicit FramePattern(const std::string& out) {
    static const std::regex conv(R"(%(0?\d{0,2})d)");
    std::string rest;
    std::size_t count = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i] != '%') continue;
      if (i + 1 < out.size() && out[i + 1] == '%') {
        ++i;
        continue;
      }
      std::smatch m;
      const std::string tail = out.substr(i);
      if (!std::regex_search(tail, m, conv, std::regex_constants::match_continuous))
        throw UsageError("-o " + out + ": a % in the name must be a frame number conversion such as %d or %04d (%% for a literal %)");
      ++count;
    }
    if (count > 1) throw UsageError("-o " + out + ": give one frame number conversion, not " + std::to_string(count));
    printf_ = count == 1;
    out_ = out;
  }

  std::string name(int frame) const {
    if (printf_) {
      std::string s(out_.size() + 32, '\0');
      const int n = std::snprintf(s.data(), s.size(), out_.c_str(), frame);
      s.resize(static_cast<std::size_t>(n));
      return s;
    }
    const std::filesystem::path p(out_);
    char num[16];
    std::snprintf(num, sizeof num, "_%04d", frame);
    return (p.parent_path() / (p.stem().string() + num + p.extension().string())).string();
  }

 private:
  std::string out_;
  bool printf_ = false;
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
  check_png_output(a.out);
  RenderOptions options;
  if (!a.size.empty()) std::tie(options.width, options.height) = parse_size(a.size, limits);
  if (a.threads < 0) throw UsageError("--threads " + std::to_string(a.threads) + ": expected 0 (all cores) or more");
  options.threads = a.threads;
  if (!a.trace.empty()) {
    options.trace = parse_trace_pixel(a.trace);
    options.trace_out = &out;
  }
  if (a.frames < 0 || a.frames > limits.max_frames)
    throw UsageError("--frames " + std::to_string(a.frames) + ": expected 1.." + std::to_string(limits.max_frames));
  if (!a.range.empty() && a.frames == 0) throw UsageError("--frame-range needs --frames N");

  const std::optional<Technique> technique = parse_technique(a);
  Scene scene = a.scene.empty()                   ? default_scene(limits)
                : !model_format(a.scene).empty() ? model_scene(a.scene, technique, limits, a.flat_normals)
                                                  : load_scene(a.scene, limits);
  for (const std::string& w : scene.warnings) err << "ffraster: warning: " << w << "\n";

  if (a.frames == 0) {
    write_png(a.out, render(scene, options, limits));
    return 0;
  }
  const FramePattern pattern(a.out);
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
  chart_font();  // a missing font fails now, not after the measurements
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

int cmd_normalmap(const std::string& in, const std::string& out, double strength, const std::string& gradient, const std::string& edges) {
  check_png_output(out);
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
  const Image height = read_image(in);
  write_png(out, height_to_normal_map(height, o));
  return 0;
}

int run(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"ffraster: a CPU rasterizer of the OpenGL 1.3-1.5 fixed-function multitexture pipeline, bit-exact at 8 bits,\n"
               "with the emboss and DOT3 bump-mapping techniques. Scene files: scenes/README.md."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every command");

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
  nm_cmd->add_option("height", nm_in, "Height map image (any format OpenImageIO reads)")->required();
  nm_cmd->add_option("-o,--output", nm_out, "Output normal map PNG")->required();
  nm_cmd->add_option("--strength", nm_strength, "Slope scale: at 1 a full-range rise over one texel tilts the normal 45 degrees");
  nm_cmd->add_option("--gradient", nm_gradient, "central_difference or sobel");
  nm_cmd->add_option("--edges", nm_edges, "wrap (tiling textures) or clamp");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    err << "ffraster: " << e.what() << "\n";
    err << "Run with --help for usage.\n";
    return 2;
  }

  if (*render_cmd) return cmd_render(ra, out, err);
  if (*figures_cmd) return cmd_figures(fig_dir, fig_threads, out);
  if (*quality_cmd) return cmd_quality(q_dir, q_size, q_threads, out);
  return cmd_normalmap(nm_in, nm_out, nm_strength, nm_gradient, nm_edges);
}

}  // namespace

int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  try {
    return run(argc, argv, out, err);
  } catch (const UsageError& e) {
    err << "ffraster: " << e.what() << "\n";
    return 2;
  } catch (const SceneError& e) {
    err << "ffraster: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "ffraster: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    err << "ffraster: internal error\n";
    return 1;
  }
}

}  // namespace ffr
