// No function of the engine (dem/) or of the campaigns (campaign/) is longer than kMaxLines:
// a longer one is split into named stages, as World::step is (README "Architecture"). The
// checker is a brace counter over the sources with comments and literals blanked out; it is
// tested on a small source first, so that a clean result on the sources means something.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr int kMaxLines = 80;

struct LongFunction {
  std::string where;  // file:line of the opening brace
  std::string head;   // the text before it, trimmed
  int lines;          // from the opening to the closing brace
};

// Comments, string and character literals replaced by spaces, line breaks kept.
std::string blank_comments_and_literals(const std::string& src) {
  std::string out = src;
  enum { code, line_comment, block_comment, string, character } state = code;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = src[i], next = i + 1 < src.size() ? src[i + 1] : '\0';
    switch (state) {
      case code:
        if (c == '/' && next == '/') state = line_comment, out[i] = ' ';
        else if (c == '/' && next == '*') state = block_comment, out[i] = ' ';
        else if (c == '"') state = string;
        else if (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(src[i - 1])))) state = character;
        break;
      case line_comment:
        if (c == '\n') state = code;
        else out[i] = ' ';
        break;
      case block_comment:
        if (c == '*' && next == '/') out[i] = out[i + 1] = ' ', ++i, state = code;
        else if (c != '\n') out[i] = ' ';
        break;
      case string:
      case character:
        if (c == '\\') out[i] = ' ', out[i + 1] = ' ', ++i;
        else if (c == (state == string ? '"' : '\'')) state = code;
        else if (c != '\n') out[i] = ' ';
        break;
    }
  }
  return out;
}

// Functions (free, member, defined in a class) whose body spans more than `max_lines` lines; a
// lambda or block inside a function counts as part of it.
std::vector<LongFunction> long_functions(const std::string& name, const std::string& src, int max_lines) {
  const std::string code = blank_comments_and_literals(src);
  // A body opens after a parameter list, maybe followed by qualifiers or a trailing return type,
  // and not after a control statement's condition.
  static const std::regex function_head(R"(\)\s*(const|noexcept|override|final|mutable|\s|->\s*[\w:<>,\s\*&]+)*$)");
  static const std::regex control_head(R"((^|[^\w])(if|for|while|switch|catch)\s*\()");
  struct Open {
    bool function;
    int line;
    std::string head;
  };
  std::vector<Open> open;
  std::vector<LongFunction> found;
  std::string head;  // the text since the last ; { or }
  int line = 1;
  auto inside_function = [&] {
    for (const Open& o : open)
      if (o.function) return true;
    return false;
  };
  for (const char c : code) {
    if (c == '\n') ++line;
    if (c == '{') {
      const std::size_t start = head.find_first_not_of(" \t\n");
      const std::string h = start == std::string::npos ? "" : head.substr(start);
      const bool fn = !inside_function() && std::regex_search(h, function_head) && !std::regex_search(h, control_head);
      open.push_back({fn, line, h});
      head.clear();
    } else if (c == '}') {
      if (!open.empty()) {
        const Open o = open.back();
        open.pop_back();
        if (o.function && line - o.line > max_lines) {
          std::string h = std::regex_replace(o.head, std::regex(R"(\s+)"), " ");
          h.erase(h.find_last_not_of(' ') + 1);
          found.push_back({name + ":" + std::to_string(o.line), h.substr(0, 100), line - o.line});
        }
      }
      head.clear();
    } else if (c == ';') {
      head.clear();
    } else {
      head += c;
    }
  }
  return found;
}

std::string listed(const std::vector<LongFunction>& v) {
  std::ostringstream s;
  for (const LongFunction& f : v) s << f.where << " (" << f.lines << " lines): " << f.head << "\n";
  return s.str();
}

std::string body_of(int lines) {
  std::string s;
  for (int i = 0; i < lines; ++i) s += "  x += " + std::to_string(i) + ";\n";
  return s;
}

TEST(FunctionLength, TheCheckerFindsALongFunctionAndNothingElse) {
  const std::string src =
      "namespace a {\n"
      "// void commented(int x) {\n"
      "struct S {\n"
      "  int member(int x) const {\n" + body_of(85) + "  }\n"
      "  int small() const { return 1; }\n"
      "};\n"
      "const char* text = \"void f() {\";\n"
      "int free_function(int x) noexcept {\n" + body_of(10) +
      "  auto lambda = [&](int y) -> int {\n" + body_of(60) + "  };\n"
      "  if (x) {\n" + body_of(20) + "  }\n"
      "  return x;\n"
      "}\n"
      "auto trailing(int x) -> std::vector<int> {\n" + body_of(79) + "}\n"
      "}  // namespace a\n";
  const auto found = long_functions("t.cpp", src, kMaxLines);
  ASSERT_EQ(found.size(), 2u) << listed(found);
  EXPECT_EQ(found[0].where, "t.cpp:4");
  EXPECT_EQ(found[0].head, "int member(int x) const");
  EXPECT_EQ(found[0].lines, 86);
  EXPECT_EQ(found[1].head, "int free_function(int x) noexcept");
  EXPECT_GT(found[1].lines, 90);
}

TEST(FunctionLength, NoFunctionOfTheEngineOrTheCampaignsIsLongerThanEightyLines) {
  std::vector<LongFunction> found;
  std::size_t files = 0;
  for (const char* part : {"dem", "campaign"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(HSCELL_SOURCE_DIR) / part)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") continue;
      std::ifstream in(e.path());
      std::stringstream text;
      text << in.rdbuf();
      const auto more = long_functions(fs::relative(e.path(), HSCELL_SOURCE_DIR).generic_string(), text.str(), kMaxLines);
      found.insert(found.end(), more.begin(), more.end());
      ++files;
    }
  ASSERT_GT(files, 80u);  // the walk found the sources
  EXPECT_EQ(listed(found), "");
}

}  // namespace
