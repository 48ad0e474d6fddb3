// tests/gl_checklist_test.cpp — gl/README.md's two checklists held to the headers and the library.
// The entry-point checklist must name exactly GL 1.5's entry points, grouped as the system headers
// declare them (gl.h's GL 1.0–1.3 without the ARB imaging subset, glext.h's GL_VERSION_1_4 and
// GL_VERSION_1_5), and every name must resolve through OSMesaGetProcAddress, which returns NULL
// for the library's stubs. The state checklist must name GL enums that gl_state_test reads.
// In: FFRASTER_SOURCE_DIR (the README and gl_state_test.cpp), FFRASTER_GL_HEADER_DIR (gl.h, glext.h).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << "cannot read " << path;
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

const std::string& readme() {
  static const std::string text = read(std::string(FFRASTER_SOURCE_DIR) + "/gl/README.md");
  return text;
}

// The lines between a heading and the next heading of any level.
std::string section(const std::string& md, const std::string& heading) {
  const std::size_t at = md.find("\n" + heading + "\n");
  if (at == std::string::npos) return {};
  const std::size_t start = at + heading.size() + 2;
  const std::size_t end = md.find("\n#", start);
  return md.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// One checklist item: "- [x] **Title** (n of n): `name`, `name`, ..." over one or more lines.
struct Item {
  std::string title;
  bool checked = false;
  long declared = -1;  // the count in parentheses
  std::vector<std::string> names;
};

std::vector<Item> items(const std::string& text) {
  std::vector<std::string> bodies;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("- [", 0) == 0) bodies.push_back(line);
    else if (!bodies.empty() && line.rfind("  ", 0) == 0) bodies.back() += " " + line;
  }
  std::vector<Item> out;
  for (const std::string& b : bodies) {
    Item it;
    it.checked = b.rfind("- [x]", 0) == 0;
    const std::size_t t0 = b.find("**"), t1 = b.find("**", t0 + 2);
    if (t0 != std::string::npos && t1 != std::string::npos) it.title = b.substr(t0 + 2, t1 - t0 - 2);
    const std::size_t p = b.find('(', t1 == std::string::npos ? 0 : t1);
    if (p != std::string::npos) it.declared = std::strtol(b.c_str() + p + 1, nullptr, 10);
    for (std::size_t q = b.find('`'); q != std::string::npos;) {
      const std::size_t e = b.find('`', q + 1);
      if (e == std::string::npos) break;
      it.names.push_back(b.substr(q + 1, e - q - 1));
      q = b.find('`', e + 1);
    }
    out.push_back(std::move(it));
  }
  return out;
}

// The names of the prototypes "GLAPI <type> [GL]APIENTRY glName (" in a piece of a header.
std::set<std::string> prototypes(const std::string& text) {
  std::set<std::string> names;
  for (std::size_t at = text.find("GLAPI"); at != std::string::npos; at = text.find("GLAPI", at + 5)) {
    const std::size_t paren = text.find('(', at), semi = text.find(';', at);
    if (paren == std::string::npos || semi < paren) continue;
    const std::string decl = text.substr(at, paren - at);
    if (decl.find("APIENTRY ") == std::string::npos) continue;  // not a prototype (a macro's use)
    std::size_t e = decl.size();
    while (e > 0 && std::isspace(static_cast<unsigned char>(decl[e - 1]))) --e;
    std::size_t b = e;
    while (b > 0 && (std::isalnum(static_cast<unsigned char>(decl[b - 1])) || decl[b - 1] == '_')) --b;
    if (decl.compare(b, 2, "gl") == 0) names.insert(decl.substr(b, e - b));
  }
  return names;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t a = text.find(from);
  EXPECT_NE(a, std::string::npos) << "no '" << from << "' in the header";
  const std::size_t b = text.find(to, a == std::string::npos ? 0 : a);
  EXPECT_NE(b, std::string::npos) << "no '" << to << "' in the header";
  if (a == std::string::npos || b == std::string::npos) return {};
  return text.substr(a, b - a);
}

const std::string& gl_h() {
  static const std::string text = read(std::string(FFRASTER_GL_HEADER_DIR) + "/gl.h");
  return text;
}
const std::string& glext_h() {
  static const std::string text = read(std::string(FFRASTER_GL_HEADER_DIR) + "/glext.h");
  return text;
}

// GL 1.5's entry points by the group the checklist names them under.
std::map<std::string, std::set<std::string>> header_groups() {
  const std::string& gl = gl_h();
  const std::string& ext = glext_h();
  return {
      {"GL 1.0 and 1.1", prototypes(gl.substr(0, gl.find(" * OpenGL 1.2")))},
      {"GL 1.2", prototypes(between(gl, " * OpenGL 1.2", " * GL_ARB_imaging"))},
      {"GL 1.3", prototypes(between(gl, " * OpenGL 1.3", " * GL_ARB_multitexture"))},
      {"GL 1.4", prototypes(between(ext, "#ifndef GL_VERSION_1_4\n", "#endif /* GL_VERSION_1_4 */"))},
      {"GL 1.5", prototypes(between(ext, "#ifndef GL_VERSION_1_5\n", "#endif /* GL_VERSION_1_5 */"))},
  };
}

std::vector<Item> entry_point_items() { return items(section(readme(), "### Entry-point checklist")); }
std::vector<Item> state_items() { return items(section(readme(), "### State checklist")); }

TEST(Checklist, EntryPointsAreGl15sAsTheHeadersGroupThem) {
  const auto groups = header_groups();
  const std::vector<Item> listed = entry_point_items();
  ASSERT_EQ(listed.size(), groups.size()) << "one item per group";
  std::size_t total = 0;
  for (const Item& it : listed) {
    SCOPED_TRACE(it.title);
    EXPECT_TRUE(it.checked);
    ASSERT_TRUE(groups.count(it.title)) << "no such group in the headers";
    const std::set<std::string>& want = groups.at(it.title);
    const std::set<std::string> have(it.names.begin(), it.names.end());
    EXPECT_EQ(have.size(), it.names.size()) << "a name listed twice";
    EXPECT_EQ(it.declared, static_cast<long>(it.names.size())) << "the count in parentheses";
    for (const std::string& n : want) EXPECT_TRUE(have.count(n)) << n << " is GL 1.5's and not listed";
    for (const std::string& n : have) EXPECT_TRUE(want.count(n)) << n << " is listed and not GL 1.5's";
    total += want.size();
  }
  std::printf("GL 1.5 entry points in the headers: %zu\n", total);
  EXPECT_EQ(total, 452u);  // 386 in gl.h (GL 1.0-1.3 without the imaging subset), 47 + 19 in glext.h
}

TEST(Checklist, EveryListedEntryPointResolves) {
  std::size_t resolved = 0;
  for (const Item& it : entry_point_items())
    for (const std::string& n : it.names) {
      EXPECT_NE(OSMesaGetProcAddress(n.c_str()), nullptr) << n << " is listed as implemented";
      ++resolved;
    }
  EXPECT_EQ(resolved, 452u);
  // The check tells stubs apart: the imaging subset's entry points are stubs, but for the two
  // GL 1.4 made core.
  const std::set<std::string> imaging = prototypes(between(gl_h(), " * GL_ARB_imaging", " * OpenGL 1.3"));
  EXPECT_EQ(imaging.size(), 34u);
  for (const std::string& n : imaging) {
    const bool core = n == "glBlendColor" || n == "glBlendEquation";
    EXPECT_EQ(OSMesaGetProcAddress(n.c_str()) != nullptr, core) << n;
  }
}

TEST(Checklist, StateVariablesAreEnumsReadByGlStateTest) {
  const std::string state_test = read(std::string(FFRASTER_SOURCE_DIR) + "/tests/gl_state_test.cpp");
  const std::string headers = gl_h() + glext_h();
  auto word = [](const std::string& text, const std::string& w) {
    for (std::size_t at = text.find(w); at != std::string::npos; at = text.find(w, at + 1)) {
      const char after = at + w.size() < text.size() ? text[at + w.size()] : ' ';
      const char before = at > 0 ? text[at - 1] : ' ';
      if (!(std::isalnum(static_cast<unsigned char>(after)) || after == '_') &&
          !(std::isalnum(static_cast<unsigned char>(before)) || before == '_'))
        return true;
    }
    return false;
  };
  const std::vector<Item> listed = state_items();
  EXPECT_GE(listed.size(), 18u);
  // A name may head two tables' variables (ALPHA_SCALE: the combiner's and pixel transfer's;
  // TEXTURE_LOD_BIAS: the object's and the unit's), but once in one table.
  std::set<std::string> seen;
  std::size_t variables = 0;
  for (const Item& it : listed) {
    SCOPED_TRACE(it.title);
    EXPECT_TRUE(it.checked);
    EXPECT_EQ(it.declared, static_cast<long>(it.names.size())) << "the count in parentheses";
    const std::set<std::string> once(it.names.begin(), it.names.end());
    EXPECT_EQ(once.size(), it.names.size()) << "a name listed twice";
    variables += it.names.size();
    for (const std::string& n : it.names) {
      seen.insert(n);
      EXPECT_TRUE(word(headers, "#define GL_" + n)) << n << " is no GL enum of the headers";
      EXPECT_TRUE(word(state_test, "GL_" + n)) << n << " is not read by gl_state_test";
    }
  }
  std::printf("state checklist: %zu names (%zu different) in %zu groups of tables\n", variables, seen.size(), listed.size());
  EXPECT_GT(variables, 350u);
}

}  // namespace
