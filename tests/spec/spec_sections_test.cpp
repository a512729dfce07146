// The specification the code cites is in the tree: every section cited as
// "operators.md N.M" (or "section N", "§N.M", a range "N.A-N.B", a list "N.A, N.B and N.C")
// in src/, tests/, bench/ and the other docs is a heading of docs/operators.md, and the
// sample files that document names exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = TOPMOD_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The section numbers of the headings ("## 4. ...": "4", "### 4.12 ...": "4.12").
std::set<std::string> headings() {
  std::set<std::string> out;
  std::istringstream in(read_text(kRoot / "docs/operators.md"));
  const std::regex heading(R"(^#{2,3} (\d+(?:\.\d+)?)\.?( |$).*)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, heading)) out.insert(m[1]);
  return out;
}

// The file's text with each line's indentation and comment marker (//, #, *) dropped and
// the lines joined by spaces, so that a citation broken across comment lines reads whole.
std::string joined_text(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::string line, out;
  const std::regex lead(R"(^\s*(//+|#+|\*+)?\s*)");
  while (std::getline(in, line))
    out += std::regex_replace(line, lead, "", std::regex_constants::format_first_only) + " ";
  return out;
}

struct Citation {
  std::string file, text, section;
};

// Every section cited in the files the project writes (docs/operators.md itself aside).
std::vector<Citation> citations() {
  const std::string num = R"(\d+(?:\.\d+)?)";
  const std::string item = num + "(?: ?(?:-|\u2013) ?" + num + ")?";
  const std::string aside = R"((?: (?:\([^)]*\)|"[^"]*"|[a-z]+))?)";
  const std::regex cite("operators\\.md\\)?:? (?:\u00a7 ?|sections? )?(" + item + "(?:" + aside + "(?:,| /| and) " +
                        item + ")*)");
  const std::regex asides(R"(\([^)]*\)|"[^"]*")");
  const std::regex one("(\\d+)(?:\\.(\\d+))?(?: ?(?:-|\u2013) ?(\\d+)(?:\\.(\\d+))?)?");
  std::vector<fs::path> files;
  for (const char* dir : {"src", "tests", "bench"})
    for (auto it = fs::recursive_directory_iterator(kRoot / dir); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && it->path().filename() == "node_modules") it.disable_recursion_pending();
      const std::string ext = it->path().extension().string();
      if (it->is_regular_file() && (ext == ".h" || ext == ".cpp" || ext == ".c" || ext == ".txt" || ext == ".md" ||
                                    ext == ".sh" || ext == ".py"))
        files.push_back(it->path());
    }
  for (const auto& e : fs::directory_iterator(kRoot / "docs"))
    if (e.path().extension() == ".md" && e.path().filename() != "operators.md") files.push_back(e.path());
  files.push_back(kRoot / "README.md");

  std::vector<Citation> out;
  for (const fs::path& p : files) {
    const std::string text = joined_text(p);
    for (std::sregex_iterator m(text.begin(), text.end(), cite), end; m != end; ++m) {
      const std::string list = std::regex_replace((*m)[1].str(), asides, "");
      for (std::sregex_iterator s(list.begin(), list.end(), one); s != end; ++s) {
        const std::string major = (*s)[1], minor = (*s)[2], major2 = (*s)[3], minor2 = (*s)[4];
        const std::string rel = fs::relative(p, kRoot).string();
        if (!major2.empty() && major2 == major && !minor.empty() && !minor2.empty()) {
          // N.A-N.B cites every section from N.A to N.B.
          for (int k = std::stoi(minor); k <= std::stoi(minor2); ++k)
            out.push_back({rel, (*m)[0], major + "." + std::to_string(k)});
          continue;
        }
        out.push_back({rel, (*m)[0], minor.empty() ? major : major + "." + minor});
        if (!major2.empty()) out.push_back({rel, (*m)[0], minor2.empty() ? major2 : major2 + "." + minor2});
      }
    }
  }
  return out;
}

TEST(Spec, HeadingsAreRead) {
  const std::set<std::string> h = headings();
  for (const char* s : {"0", "0.1", "0.8", "1.1", "1.17", "2.9", "3.6", "4", "4.32", "5.12", "6", "6.2"})
    EXPECT_EQ(h.count(s), 1u) << s;
  EXPECT_EQ(h.count("7"), 0u);
}

TEST(Spec, EveryCitedSectionIsAHeading) {
  const std::set<std::string> h = headings();
  const std::vector<Citation> cited = citations();
  // The code cites the specification about eighty times; far fewer found means the
  // search, not the code, has changed.
  EXPECT_GE(cited.size(), 70u);
  std::set<std::string> files;
  for (const Citation& c : cited) {
    files.insert(c.file);
    EXPECT_EQ(h.count(c.section), 1u) << c.file << ": \"" << c.text << "\" cites " << c.section
                                      << ", which docs/operators.md has no heading for";
  }
  EXPECT_GE(files.size(), 30u);
}

TEST(Spec, CitationFormsAreRead) {
  // The forms the code uses, each found by the same search.
  std::set<std::string> sections;
  for (const Citation& c : citations())
    if (c.file == "src/ops/basics.h" || c.file == "src/remesh/misc_schemes.h" || c.file == "src/io/stl_io.cpp" ||
        c.file == "src/remesh/face_copy.h" || c.file == "docs/core.md")
      sections.insert(c.file + " " + c.section);
  for (const char* want : {"src/ops/basics.h 1.5", "src/ops/basics.h 1.11", "src/ops/basics.h 1.17",  // range
                           "src/remesh/misc_schemes.h 4.6", "src/remesh/misc_schemes.h 4.29",  // over a line break
                           "src/io/stl_io.cpp 0.8", "src/remesh/face_copy.h 4", "src/remesh/face_copy.h 4.31",
                           "docs/core.md 1.4"})  // "§1.1–1.4"
    EXPECT_EQ(sections.count(want), 1u) << want;
}

TEST(Spec, NamesTheProjectsSampleFiles) {
  const std::string text = read_text(kRoot / "docs/operators.md");
  EXPECT_EQ(text.find("assets-topmod"), std::string::npos);
  const std::regex path(R"(\.\./assets/[A-Za-z0-9_./-]*)");
  int named = 0;
  for (std::sregex_iterator m(text.begin(), text.end(), path), end; m != end; ++m, ++named)
    EXPECT_TRUE(fs::exists(kRoot / "docs" / m->str())) << m->str();
  EXPECT_GE(named, 2);
}

}  // namespace
