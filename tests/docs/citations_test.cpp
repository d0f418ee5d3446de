// Every citation resolves inside a clone of the repository.
//
// A citation names a document and, in quotes right after it, headings of that document:
// `docs/reference/gmr27-sources.md, "Byte unpacker" and "Internal self-test"` (gmr27-sources.md
// alone means the same file), or `docs/renderer.md, "Shading"`. Each quoted heading must be a
// heading of the named file. Device files (grinnell/device with a `Models:` line) must name their
// sources that way. No file may cite notes kept outside the repository, and none may name an
// absolute path outside the standard system folders (/tmp, /dev, /usr, /proc, /etc, /bin).
#include <gtest/gtest.h>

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

const fs::path ROOT = TEMPUS_SOURCE_DIR;
const char* SOURCES_DOC = "docs/reference/gmr27-sources.md";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The repository's text files that docs, comments and scripts live in.
std::vector<fs::path> textFiles() {
  static const std::set<std::string> EXTENSIONS = {
      ".h", ".cpp", ".cmake", ".md", ".gws", ".seq", ".sh", ".surf", ".txt", ".json", ".yml"};
  std::vector<fs::path> files;
  for (const char* top : {"tempus", "surfsup", "grinnell", "tools", "tests", "docs", "scripts",
                          "bench", "imageio", "cmake", "scenes"}) {
    if (!fs::exists(ROOT / top)) continue;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(ROOT / top)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      const bool script = e.path().parent_path() == ROOT / "scripts";
      if (EXTENSIONS.count(ext) || script || e.path().filename() == "CMakeLists.txt")
        files.push_back(e.path());
    }
  }
  for (const char* f : {"README.md", "CMakeLists.txt", "CMakePresets.json"})
    files.push_back(ROOT / f);
  // This file holds the checkers' planted examples.
  std::erase(files, ROOT / "tests/docs/citations_test.cpp");
  return files;
}

// Comment markers at line starts removed and lines joined, so a citation may run across lines.
std::string joined(const std::string& text) {
  static const std::regex MARKER(R"((^|\n)[ \t]*(//+|;+|#+)?[ \t]*)");
  return std::regex_replace(text, MARKER, " ");
}

// The headings of a markdown document, without their # marks.
std::set<std::string> headings(const std::string& markdown) {
  std::set<std::string> out;
  static const std::regex HEADING(R"((^|\n)#{1,6} +([^\n]+))");
  for (std::sregex_iterator it(markdown.begin(), markdown.end(), HEADING), end; it != end; ++it) {
    std::string h = (*it)[2];
    while (!h.empty() && (h.back() == ' ' || h.back() == '\r')) h.pop_back();
    out.insert(h);
  }
  return out;
}

struct Citation {
  std::string document;  // repository-relative path
  std::string heading;
};

// Every citation in `text`: a document path, then `, "A"`, `, "B"`, ` and "C"`, ...
std::vector<Citation> citations(const std::string& text) {
  std::vector<Citation> out;
  static const std::regex CITE(
      R"(((docs/)?(reference/)?[A-Za-z0-9_-]+\.md),((?:\s*(?:,|and|or)?\s*"[^"]+")+))");
  static const std::regex QUOTED(R"x("([^"]+)")x");
  const std::string flat = joined(text);
  for (std::sregex_iterator it(flat.begin(), flat.end(), CITE), end; it != end; ++it) {
    std::string doc = (*it)[1];
    if (doc == "gmr27-sources.md" || doc == "reference/gmr27-sources.md") doc = SOURCES_DOC;
    if (doc.rfind("docs/", 0) != 0) continue;  // only paths that say where the document is
    const std::string list = (*it)[4];
    for (std::sregex_iterator q(list.begin(), list.end(), QUOTED); q != std::sregex_iterator();
         ++q) {
      out.push_back({doc, (*q)[1]});
    }
  }
  return out;
}

// The citations of `text` whose document or heading does not exist.
std::vector<std::string> unresolved(const std::string& text,
                                    const std::map<std::string, std::set<std::string>>& docs) {
  std::vector<std::string> bad;
  for (const Citation& c : citations(text)) {
    const auto d = docs.find(c.document);
    if (d == docs.end()) {
      bad.push_back(c.document + " (no such document)");
    } else if (!d->second.count(c.heading)) {
      bad.push_back(c.document + ", \"" + c.heading + "\"");
    }
  }
  return bad;
}

std::map<std::string, std::set<std::string>> documentHeadings() {
  std::map<std::string, std::set<std::string>> docs;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(ROOT / "docs")) {
    if (e.path().extension() == ".md")
      docs[fs::relative(e.path(), ROOT).generic_string()] = headings(slurp(e.path()));
  }
  return docs;
}

// Absolute paths outside the standard system folders.
std::vector<std::string> absolutePaths(const std::string& text) {
  // A path that starts with one of the repository's own folders is a fragment appended to the
  // source root (TEMPUS_SOURCE_DIR "/tests/..."), not a machine's path.
  static const std::set<std::string> ALLOWED = {"tmp",    "dev",     "usr",  "proc",   "etc",
                                                "bin",    "tests",   "docs", "scenes", "grinnell",
                                                "tempus", "surfsup", "tools"};
  static const std::regex PATH(
      R"((^|[\s`'"(<=,:\[])/([A-Za-z_][A-Za-z0-9._-]*)(/[A-Za-z0-9._-]+)*)");
  std::vector<std::string> bad;
  for (std::sregex_iterator it(text.begin(), text.end(), PATH), end; it != end; ++it) {
    const std::string first = (*it)[2];
    if (!ALLOWED.count(first) && (*it)[3].matched)
      bad.push_back((*it).str(0).substr((*it)[1].length()));
  }
  return bad;
}

TEST(Citations, TheCheckersCatchWhatTheyShould) {
  const std::map<std::string, std::set<std::string>> docs = {
      {SOURCES_DOC, {"Byte unpacker", "Readback"}}, {"docs/renderer.md", {"Shading"}}};
  EXPECT_TRUE(
      unresolved(
          "// Sources: docs/reference/gmr27-sources.md, \"Byte unpacker\" and\n// \"Readback\".",
          docs)
          .empty());
  EXPECT_TRUE(unresolved("; see gmr27-sources.md, \"Readback\"", docs).empty());
  EXPECT_EQ(unresolved("(gmr27-sources.md, \"Byte unpacker\", \"Zoom\")", docs),
            std::vector<std::string>{std::string(SOURCES_DOC) + ", \"Zoom\""});
  EXPECT_EQ(unresolved("docs/renderer.md, \"Shading\" and \"Colour\"", docs),
            std::vector<std::string>{"docs/renderer.md, \"Colour\""});
  EXPECT_EQ(unresolved("docs/nowhere.md, \"X\"", docs),
            std::vector<std::string>{"docs/nowhere.md (no such document)"});
  EXPECT_TRUE(
      absolutePaths(
          "gmr27 serve --socket /tmp/gmr27.sock; /dev/null; a / b; I/O; https://example.org/x")
          .empty());
  EXPECT_EQ(absolutePaths("read `/home/someone/notes.md` and /work/shared/x"),
            (std::vector<std::string>{"/home/someone/notes.md", "/work/shared/x"}));
}

TEST(Citations, EveryCitedHeadingExists) {
  const std::map<std::string, std::set<std::string>> docs = documentHeadings();
  ASSERT_TRUE(docs.count(SOURCES_DOC));
  std::size_t cited = 0;
  for (const fs::path& f : textFiles()) {
    const std::string text = slurp(f);
    cited += citations(text).size();
    for (const std::string& bad : unresolved(text, docs)) {
      ADD_FAILURE() << fs::relative(f, ROOT).generic_string() << " cites " << bad;
    }
  }
  EXPECT_GT(cited, 100u);
}

TEST(Citations, EveryDeviceFileNamesItsSources) {
  const std::set<std::string> entries = headings(slurp(ROOT / SOURCES_DOC));
  for (const char* dir : {"grinnell/device/src", "grinnell/device/include/grinnell/device"}) {
    for (const fs::directory_entry& e : fs::directory_iterator(ROOT / dir)) {
      const std::string text = slurp(e.path());
      if (text.find("// Models:") == std::string::npos) continue;
      const std::size_t at = text.find("// Sources:");
      ASSERT_NE(at, std::string::npos) << e.path().filename() << " has Models: but no Sources:";
      const std::size_t end = text.find("\n// Not emulated:", at);
      const std::string sources =
          text.substr(at, end == std::string::npos ? std::string::npos : end - at);
      std::size_t named = 0;
      for (const Citation& c : citations(sources))
        named += c.document == SOURCES_DOC && entries.count(c.heading);
      EXPECT_GT(named, 0u) << e.path().filename() << ": its Sources: names no entry of "
                           << SOURCES_DOC;
    }
  }
}

TEST(Citations, NoNotesOutsideTheRepositoryAreCited) {
  static const std::regex OUTSIDE(R"(fact sheet|design\.md|gmr27-facts|style\.md)",
                                  std::regex::icase);
  for (const fs::path& f : textFiles()) {
    const std::string text = slurp(f);
    std::smatch m;
    if (std::regex_search(text, m, OUTSIDE)) {
      ADD_FAILURE() << fs::relative(f, ROOT).generic_string() << " cites \"" << m.str(0)
                    << "\", which is not in the repository";
    }
  }
}

TEST(Citations, NoAbsolutePathsOutsideTheSystemFolders) {
  for (const fs::path& f : textFiles()) {
    for (const std::string& p : absolutePaths(slurp(f))) {
      ADD_FAILURE() << fs::relative(f, ROOT).generic_string() << " names the absolute path " << p;
    }
  }
}

}  // namespace
