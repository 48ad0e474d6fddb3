// tests/docs_test.cpp — the documentation stands on its own (docs/README.md):
//   * no tracked text file points outside the repository (a parent-directory "shared" folder,
//     or its spec/ and seed/ subfolders, which a clone does not have);
//   * every relative Markdown link in every tracked .md file resolves to a tracked file or a
//     folder holding tracked files, inside the repository, and every #anchor into a .md file
//     names one of its headings (GitHub's heading slugs).
// The tracked files come from `git ls-files` in FFRASTER_SOURCE_DIR; outside a git checkout
// (or where git refuses the folder) the tree is walked instead, skipping build*/ folders and
// .git. The checker itself is tested on small in-memory trees, so that it is known to fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// A tree of files: repository-relative path ('/'-separated) -> contents.
using Tree = std::map<std::string, std::string>;

bool is_binary(const std::string& text) {
  // git's heuristic: a NUL byte in the first 8000 bytes.
  return text.substr(0, 8000).find('\0') != std::string::npos;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

// ---- Check 1: nothing points outside the repository ----------------------------------------

// The patterns are written so that this file does not match them itself.
const std::regex& outside_pattern() {
  static const std::regex re(R"(\.\./shared|shared/(spec|seed))");
  return re;
}

std::vector<std::string> outside_references(const Tree& tree) {
  std::vector<std::string> problems;
  for (const auto& [path, text] : tree) {
    if (is_binary(text)) continue;
    const auto lines = lines_of(text);
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (std::regex_search(lines[i], outside_pattern()))
        problems.push_back(path + ":" + std::to_string(i + 1) + ": points outside the repository: " + lines[i]);
  }
  return problems;
}

// ---- Check 2: relative Markdown links resolve -----------------------------------------------

// Decodes one UTF-8 code point at text[i], advancing i (invalid bytes decode as themselves).
std::uint32_t next_code_point(const std::string& text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  if (i + static_cast<std::size_t>(extra) >= text.size()) extra = 0;
  std::uint32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1Fu) : extra == 2 ? (c & 0x0Fu) : (c & 0x07u);
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + static_cast<std::size_t>(k)) & 0x3Fu);
  i += 1 + static_cast<std::size_t>(extra);
  return cp;
}

// Non-ASCII punctuation and symbols that GitHub's slugger drops (it keeps letters, marks,
// numbers and connector punctuation). A close approximation, enough for these pages.
bool dropped_non_ascii(std::uint32_t cp) {
  if (cp >= 0x00A0 && cp <= 0x00BF)  // Latin-1 punctuation, except the letters and numbers
    return !(cp == 0xAA || cp == 0xB2 || cp == 0xB3 || cp == 0xB5 || cp == 0xB9 || cp == 0xBA || (cp >= 0xBC && cp <= 0xBE));
  return cp == 0xD7 || cp == 0xF7 || (cp >= 0x2000 && cp <= 0x206F) || (cp >= 0x2190 && cp <= 0x23FF) ||
         (cp >= 0x25A0 && cp <= 0x27BF) || (cp >= 0x3000 && cp <= 0x303F);
}

// GitHub's anchor for a heading's text: inline links reduced to their text, lower case,
// punctuation dropped, each space a hyphen.
std::string slug(std::string heading) {
  heading = std::regex_replace(heading, std::regex(R"(!?\[([^\]]*)\]\([^)]*\))"), "$1");
  std::string out;
  for (std::size_t i = 0; i < heading.size();) {
    const auto c = static_cast<unsigned char>(heading[i]);
    if (c < 0x80) {
      ++i;
      if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
      else if (c == ' ') out += '-';
      else if (c == '-' || c == '_') out += static_cast<char>(c);
      continue;
    }
    const std::size_t start = i;
    const std::uint32_t cp = next_code_point(heading, i);
    if (!dropped_non_ascii(cp)) out += heading.substr(start, i - start);
  }
  return out;
}

// Lines of a Markdown file outside fenced code blocks, with inline code spans blanked out (kept
// for headings: GitHub's slug keeps a code span's text and drops its backticks).
std::vector<std::pair<std::size_t, std::string>> prose_lines(const std::string& text, bool blank_code = true) {
  std::vector<std::pair<std::size_t, std::string>> out;
  const auto lines = lines_of(text);
  std::string fence;  // the open fence's marker ("```" or "~~~"), empty outside a fence
  static const std::regex fence_re(R"(^ {0,3}(`{3,}|~{3,}))");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (std::regex_search(lines[i], m, fence_re)) {
      const std::string marker = m[1].str();
      if (fence.empty()) fence = marker;
      else if (marker[0] == fence[0] && marker.size() >= fence.size()) fence.clear();
      continue;
    }
    if (!fence.empty()) continue;
    // Blank out code spans: a run of n backticks up to the next run of exactly n.
    std::string line = lines[i];
    for (std::size_t p = 0; blank_code && p < line.size();) {
      if (line[p] != '`') { ++p; continue; }
      std::size_t n = 0;
      while (p + n < line.size() && line[p + n] == '`') ++n;
      std::size_t q = p + n, close = std::string::npos;
      while (q < line.size()) {
        if (line[q] != '`') { ++q; continue; }
        std::size_t k = 0;
        while (q + k < line.size() && line[q + k] == '`') ++k;
        if (k == n) { close = q; break; }
        q += k;
      }
      if (close == std::string::npos) { p += n; continue; }
      std::fill(line.begin() + static_cast<std::ptrdiff_t>(p), line.begin() + static_cast<std::ptrdiff_t>(close + n), ' ');
      p = close + n;
    }
    out.emplace_back(i + 1, line);
  }
  return out;
}

// The anchors a Markdown file defines: its ATX headings' slugs (duplicates numbered as GitHub
// does) and explicit <a name=...> / id=... anchors.
std::set<std::string> anchors_of(const std::string& text) {
  std::set<std::string> out;
  std::map<std::string, int> seen;
  static const std::regex heading_re(R"(^ {0,3}#{1,6}\s+(.*?)\s*#*\s*$)");
  static const std::regex html_re(R"#((?:name|id)\s*=\s*"([^"]+)")#");
  for (const auto& [number, line] : prose_lines(text, false)) {
    (void)number;
    std::smatch m;
    if (std::regex_match(line, m, heading_re)) {
      const std::string s = slug(m[1].str());
      const int n = seen[s]++;
      out.insert(n == 0 ? s : s + "-" + std::to_string(n));
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), html_re); it != std::sregex_iterator(); ++it)
      out.insert((*it)[1].str());
  }
  return out;
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Every link target in a Markdown file: inline links and images, and reference definitions.
struct Link {
  std::size_t line;
  std::string target;
};
std::vector<Link> links_of(const std::string& text) {
  std::vector<Link> out;
  static const std::regex inline_re(R"(\]\(\s*(<[^>]*>|[^)\s]*)(?:\s+(?:"[^"]*"|'[^']*'))?\s*\))");
  static const std::regex reference_re(R"(^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+))");
  for (const auto& [number, line] : prose_lines(text)) {
    for (auto it = std::sregex_iterator(line.begin(), line.end(), inline_re); it != std::sregex_iterator(); ++it)
      out.push_back({number, (*it)[1].str()});
    std::smatch m;
    if (std::regex_search(line, m, reference_re)) out.push_back({number, m[1].str()});
  }
  for (Link& l : out)
    if (l.target.size() >= 2 && l.target.front() == '<' && l.target.back() == '>') l.target = l.target.substr(1, l.target.size() - 2);
  return out;
}

std::vector<std::string> broken_links(const Tree& tree) {
  std::set<std::string> folders;  // every folder that holds a tracked file, "" for the root
  for (const auto& [path, text] : tree) {
    (void)text;
    for (auto p = fs::path(path).parent_path(); !p.empty(); p = p.parent_path()) folders.insert(p.generic_string());
  }
  folders.insert("");
  std::map<std::string, std::set<std::string>> anchor_cache;
  const auto anchors = [&](const std::string& md) -> const std::set<std::string>& {
    auto it = anchor_cache.find(md);
    if (it == anchor_cache.end()) it = anchor_cache.emplace(md, anchors_of(tree.at(md))).first;
    return it->second;
  };
  static const std::regex scheme_re(R"(^([A-Za-z][A-Za-z0-9+.-]*:|//))");

  std::vector<std::string> problems;
  for (const auto& [path, text] : tree) {
    if (!ends_with(path, ".md") || is_binary(text)) continue;
    for (const Link& link : links_of(text)) {
      const std::string where = path + ":" + std::to_string(link.line) + ": link '" + link.target + "': ";
      if (link.target.empty()) {
        problems.push_back(where + "empty target");
        continue;
      }
      if (std::regex_search(link.target, scheme_re)) continue;  // a URL: not checked offline
      const auto hash = link.target.find('#');
      const std::string file_part = percent_decode(link.target.substr(0, hash));
      const std::string anchor = hash == std::string::npos ? "" : link.target.substr(hash + 1);

      std::string resolved;
      if (file_part.empty()) {
        resolved = path;
      } else {
        const fs::path base = file_part[0] == '/' ? fs::path(file_part.substr(1)) : fs::path(path).parent_path() / file_part;
        resolved = base.lexically_normal().generic_string();
        if (resolved == ".") resolved.clear();
        while (!resolved.empty() && resolved.back() == '/') resolved.pop_back();
        if (resolved == ".." || resolved.rfind("../", 0) == 0) {
          problems.push_back(where + "points outside the repository");
          continue;
        }
      }
      const bool is_file = tree.count(resolved) != 0;
      if (!is_file && folders.count(resolved) == 0) {
        problems.push_back(where + "no tracked file or folder '" + resolved + "'");
        continue;
      }
      if (!anchor.empty() && is_file && ends_with(resolved, ".md") && anchors(resolved).count(percent_decode(anchor)) == 0)
        problems.push_back(where + "no heading '#" + anchor + "' in " + resolved);
    }
  }
  return problems;
}

// ---- The repository -------------------------------------------------------------------------

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Tracked paths from git, or an empty list when git cannot say.
std::vector<std::string> git_tracked(const fs::path& root) {
  const std::string command = "git -C \"" + root.string() + "\" ls-files -z 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  if (pclose(pipe) != 0) return {};
  std::vector<std::string> paths;
  for (std::size_t start = 0, end; (end = out.find('\0', start)) != std::string::npos; start = end + 1)
    paths.push_back(out.substr(start, end - start));
  return paths;
}

std::vector<std::string> walked(const fs::path& root) {
  std::vector<std::string> paths;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) paths.push_back(fs::relative(it->path(), root).generic_string());
  }
  return paths;
}

const Tree& repository() {
  static const Tree tree = [] {
    const fs::path root = FFRASTER_SOURCE_DIR;
    std::vector<std::string> paths = git_tracked(root);
    if (paths.empty()) paths = walked(root);
    Tree t;
    for (const std::string& p : paths)
      if (fs::is_regular_file(root / p)) t[p] = read_file(root / p);  // deleted, not yet staged: skipped
    return t;
  }();
  return tree;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += p + "\n";
  return out;
}

// ---- Tests ----------------------------------------------------------------------------------

TEST(Docs, RepositoryIsSeen) {
  const Tree& tree = repository();
  ASSERT_TRUE(tree.count("README.md")) << "FFRASTER_SOURCE_DIR " << FFRASTER_SOURCE_DIR << " has no README.md";
  EXPECT_TRUE(tree.count("docs/datapath.md"));
  EXPECT_TRUE(tree.count("tests/docs_test.cpp"));
}

TEST(Docs, NoTrackedFilePointsOutsideTheRepository) {
  const auto problems = outside_references(repository());
  EXPECT_TRUE(problems.empty()) << problems.size() << " reference(s) outside the repository:\n" << joined(problems);
}

TEST(Docs, EveryRelativeMarkdownLinkResolves) {
  const auto problems = broken_links(repository());
  EXPECT_TRUE(problems.empty()) << problems.size() << " broken link(s):\n" << joined(problems);
}

// The checker on small trees: it must find what is planted, and only that.

TEST(DocsChecker, FindsPlantedOutsideReferences) {
  const std::string up = std::string("..") + "/";
  Tree t{{"a.cpp", "// see " + up + "shar" "ed/x\nint x;\n"},
         {"b.md", "text\nsee shar" "ed/sp" "ec/README.md\n"},
         {"c.md", "shared folders, spec and seed, are fine words\n"},
         {"d.bin", std::string("\0", 1) + up + "shar" "ed"}};
  const auto problems = outside_references(t);
  ASSERT_EQ(problems.size(), 2u) << joined(problems);
  EXPECT_EQ(problems[0].rfind("a.cpp:1:", 0), 0u);
  EXPECT_EQ(problems[1].rfind("b.md:2:", 0), 0u);
}

TEST(DocsChecker, FindsPlantedBrokenLinks) {
  Tree t{{"README.md",
          "# Top\n"
          "[ok](docs/a.md) [ok](docs/a.md#a-title--with-punctuation) [ok](#top) [ok](docs/)\n"
          "[ok](https://example.com/x.md) ![ok](img/p.png \"title\") [ok](/docs/a.md#second-1)\n"
          "[missing](docs/nope.md)\n"
          "[bad anchor](docs/a.md#no-such-heading)\n"
          "[outside](../elsewhere/README.md)\n"
          "`[in code](nope.md)`\n"
          "```\n[in a fence](nope.md)\n```\n"
          "[ref]: docs/also-missing.md\n"},
         {"docs/a.md", "# A title — with (punctuation)!\n## Second\n## Second\n"},
         {"img/p.png", std::string("\0PNG", 4)}};
  const auto problems = broken_links(t);
  ASSERT_EQ(problems.size(), 4u) << joined(problems);
  EXPECT_NE(problems[0].find("README.md:4: link 'docs/nope.md'"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("no heading '#no-such-heading'"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("outside the repository"), std::string::npos) << problems[2];
  EXPECT_NE(problems[3].find("docs/also-missing.md"), std::string::npos) << problems[3];
}

TEST(DocsChecker, SlugsFollowGitHub) {
  EXPECT_EQ(slug("The datapath (the contract)"), "the-datapath-the-contract");
  EXPECT_EQ(slug("Coverage (setup.cpp, traverse.cpp)"), "coverage-setupcpp-traversecpp");
  EXPECT_EQ(slug("scenes/ — scene files"), "scenes--scene-files");
  EXPECT_TRUE(anchors_of("## Measuring: `ffraster quality`\n").count("measuring-ffraster-quality"));
  EXPECT_EQ(slug("8.2 DOT3, after Paul's Projects \"Simple Bump Mapping\""), "82-dot3-after-pauls-projects-simple-bump-mapping");
  EXPECT_EQ(slug("What \"exact\" means here"), "what-exact-means-here");
  EXPECT_EQ(slug("`code` and [a link](x.md)"), "code-and-a-link");
}

}  // namespace
