// bench/immediate.cpp — immediate-mode call throughput: libffraster-gl beside Mesa's libOSMesa.
//   BM_Immediate/ffraster  one glBegin(GL_TRIANGLES), 1,000,000 × (glColor4f, glTexCoord2f,
//                          glVertex3f), glEnd, glFinish, into a 64×64 RGBA viewport with a 64²
//                          RGBA8 texture bound (LINEAR, MODULATE); small triangles all over it
//   BM_Immediate/mesa      the same calls into Mesa's llvmpipe
// items_per_second counts GL calls (3,000,000 per iteration plus glBegin, glEnd and glFinish);
// "vertices/s" the vertices.
// The executable links libffraster-gl; Mesa's libOSMesa, which exports the same names, is only
// dlopen()ed, RTLD_LOCAL | RTLD_DEEPBIND so that its own calls bind to its own symbols, and
// called through dlsym()ed pointers. ffraster is called through pointers too, the same path.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr int kSide = 64;
constexpr int kVertices = 1000000;

// The entry points the benchmark calls, from one library or the other.
struct Api {
  OSMesaContext (*CreateContextExt)(GLenum, GLint, GLint, GLint, OSMesaContext);
  GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  void (*DestroyContext)(OSMesaContext);
  void (*Begin)(GLenum);
  void (*End)();
  void (*Vertex3f)(GLfloat, GLfloat, GLfloat);
  void (*Color4f)(GLfloat, GLfloat, GLfloat, GLfloat);
  void (*TexCoord2f)(GLfloat, GLfloat);
  void (*Finish)();
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*BindTexture)(GLenum, GLuint);
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*);
  void (*TexParameteri)(GLenum, GLenum, GLint);
  void (*TexEnvi)(GLenum, GLenum, GLint);
  void (*Enable)(GLenum);
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
  void (*Clear)(GLbitfield);
  const GLubyte* (*GetString)(GLenum);
};

Api ffraster_api() {
  return {OSMesaCreateContextExt, OSMesaMakeCurrent, OSMesaDestroyContext, glBegin, glEnd, glVertex3f, glColor4f, glTexCoord2f,
          glFinish, glViewport, glBindTexture, glTexImage2D, glTexParameteri, glTexEnvi, glEnable, glClearColor, glClear,
          glGetString};
}

// Mesa's, or false with a reason.
bool mesa_api(Api& a, std::string& why) {
  void* lib = dlopen(FFRASTER_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
  if (!lib) {
    why = dlerror();
    return false;
  }
  bool ok = true;
  auto get = [&](auto& fn, const char* name) {
    void* p = dlsym(lib, name);
    if (!p) ok = false, why = std::string("no ") + name;
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(p);
  };
  get(a.CreateContextExt, "OSMesaCreateContextExt");
  get(a.MakeCurrent, "OSMesaMakeCurrent");
  get(a.DestroyContext, "OSMesaDestroyContext");
  get(a.Begin, "glBegin");
  get(a.End, "glEnd");
  get(a.Vertex3f, "glVertex3f");
  get(a.Color4f, "glColor4f");
  get(a.TexCoord2f, "glTexCoord2f");
  get(a.Finish, "glFinish");
  get(a.Viewport, "glViewport");
  get(a.BindTexture, "glBindTexture");
  get(a.TexImage2D, "glTexImage2D");
  get(a.TexParameteri, "glTexParameteri");
  get(a.TexEnvi, "glTexEnvi");
  get(a.Enable, "glEnable");
  get(a.ClearColor, "glClearColor");
  get(a.Clear, "glClear");
  get(a.GetString, "glGetString");
  return ok;
}

// The vertex stream: triangles of a few pixels each, spread over the viewport (clip space, the
// identity matrices), each vertex with its own colour and texture coordinate.
struct Stream {
  std::vector<float> v;  // x y z  r g b a  s t
  Stream() {
    v.reserve(static_cast<std::size_t>(kVertices) * 9);
    std::uint32_t s = 12345;
    auto next = [&] {
      s = s * 1664525u + 1013904223u;
      return static_cast<float>(s >> 8) / 16777216.0f;  // [0, 1)
    };
    float cx = 0, cy = 0;
    for (int i = 0; i < kVertices; ++i) {
      if (i % 3 == 0) cx = next() * 2 - 1, cy = next() * 2 - 1;
      const float x = cx + (next() - 0.5f) * 0.12f, y = cy + (next() - 0.5f) * 0.12f;  // ~4 px
      v.insert(v.end(), {x, y, next() - 0.5f, next(), next(), next(), 1.0f, (x + 1) * 0.5f, (y + 1) * 0.5f});
    }
  }
};

const Stream& stream() {
  static const Stream s;
  return s;
}

struct Target {
  Api api{};
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(kSide * kSide * 4);
  std::string error;

  explicit Target(const Api& a) : api(a) {
    ctx = api.CreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx || !api.MakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      error = "no context";
      return;
    }
    std::vector<std::uint8_t> tex(kSide * kSide * 4);
    for (std::size_t i = 0; i < tex.size(); ++i) tex[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
    api.Viewport(0, 0, kSide, kSide);
    api.BindTexture(GL_TEXTURE_2D, 1);
    api.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSide, kSide, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
    api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    api.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    api.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    api.Enable(GL_TEXTURE_2D);
    api.ClearColor(0, 0, 0, 1);
    api.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  ~Target() {
    if (ctx) {
      api.MakeCurrent(nullptr, nullptr, 0, 0, 0);  // ffraster's form; Mesa accepts it too
      api.DestroyContext(ctx);
    }
  }
  void frame() const {
    const float* p = stream().v.data();
    api.Begin(GL_TRIANGLES);
    for (int i = 0; i < kVertices; ++i, p += 9) {
      api.Color4f(p[3], p[4], p[5], p[6]);
      api.TexCoord2f(p[7], p[8]);
      api.Vertex3f(p[0], p[1], p[2]);
    }
    api.End();
    api.Finish();
  }
};

void run(benchmark::State& st, Target& t) {
  if (!t.error.empty()) return st.SkipWithError(t.error.c_str());
  t.api.MakeCurrent(t.ctx, t.buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide);
  t.frame();  // warm-up (Mesa compiles its shader)
  for (auto _ : st) {
    t.frame();
    benchmark::DoNotOptimize(t.buffer.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * (3 * static_cast<std::int64_t>(kVertices) + 3));
  st.counters["vertices/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * kVertices, benchmark::Counter::kIsRate);
  std::uint64_t sum = 0;
  for (std::uint8_t b : t.buffer) sum += b;
  st.counters["checksum"] = static_cast<double>(sum);  // something was drawn (not 64·64·255)
  if (const GLubyte* r = t.api.GetString(GL_RENDERER)) st.SetLabel(reinterpret_cast<const char*>(r));
}

void BM_ImmediateFfraster(benchmark::State& st) {
  static Target t(ffraster_api());
  run(st, t);
}

void BM_ImmediateMesa(benchmark::State& st) {
  static Api api{};
  static std::string why;
  static const bool ok = [] {
    // llvmpipe's threads as fillrate sets them: LP_NUM_THREADS from OMP_NUM_THREADS (default 1).
    const char* n = std::getenv("OMP_NUM_THREADS");
    setenv("LP_NUM_THREADS", n ? n : "1", 0);
    return mesa_api(api, why);
  }();
  if (!ok) return st.SkipWithError(why.c_str());
  static Target t(api);
  run(st, t);
}

}  // namespace

BENCHMARK(BM_ImmediateFfraster)->Name("BM_Immediate/ffraster")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ImmediateMesa)->Name("BM_Immediate/mesa")->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
