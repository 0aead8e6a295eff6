#pragma once
// The commands a README shows with their output, and the comparison of that output with what
// the command prints now. A block is a fenced code block (```); in it, a line "$ COMMAND"
// starts a command and the lines up to the next "$ " line or the block's end are its output.
// Numbers are compared at the precision the text writes them (one unit of the last digit
// shown), everything else word for word; a line "..." in the text stands for any lines.
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace hscell::doctest {

struct ShownCommand {
  std::string command;
  std::vector<std::string> output;  // as the text shows it
  std::size_t line = 0;             // of the "$ " line in the file
};

inline std::vector<ShownCommand> shown_commands(const std::string& markdown) {
  std::vector<ShownCommand> out;
  std::istringstream in(markdown);
  std::string line;
  bool in_block = false;
  std::size_t lineno = 0;
  ShownCommand* current = nullptr;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      current = nullptr;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("$ ", 0) == 0) {
      out.push_back({line.substr(2), {}, lineno});
      current = &out.back();
    } else if (current) {
      current->output.push_back(line);
    }
  }
  // Trailing blank lines are layout, not output.
  for (ShownCommand& c : out)
    while (!c.output.empty() && c.output.back().find_first_not_of(' ') == std::string::npos) c.output.pop_back();
  return out;
}

struct Token {
  std::string text;
  bool number = false;
  double value = 0;
  double unit = 0;  // one unit of the last digit written
};

inline std::vector<Token> tokens(const std::string& line) {
  static const std::regex re(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|[^\s,0-9]+|,)");
  std::vector<Token> out;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), re); it != std::sregex_iterator(); ++it) {
    Token t{it->str()};
    const std::string mantissa = (*it)[1].str();
    if (!mantissa.empty()) {
      t.number = true;
      t.value = std::strtod(t.text.c_str(), nullptr);
      const auto dot = mantissa.find('.');
      const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
      const int exponent = (*it)[2].matched ? std::atoi((*it)[2].str().c_str() + 1) : 0;
      t.unit = std::pow(10.0, exponent - decimals);
    }
    out.push_back(t);
  }
  return out;
}

// Empty when the printed line agrees with the shown one; otherwise what differs.
inline std::string line_difference(const std::string& shown, const std::string& printed) {
  const std::vector<Token> a = tokens(shown), b = tokens(printed);
  if (a.size() != b.size()) return "'" + printed + "' has another shape than the text's '" + shown + "'";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].number && b[i].number) {
      if (std::fabs(a[i].value - b[i].value) > a[i].unit * (1 + 1e-9))
        return "number " + b[i].text + " where the text shows " + a[i].text + " (in '" + shown + "')";
    } else if (a[i].text != b[i].text) {
      return "'" + b[i].text + "' where the text shows '" + a[i].text + "' (in '" + shown + "')";
    }
  }
  return {};
}

// Lines whose value is a measured time: only their name is compared.
inline bool is_timing_line(const std::string& line) {
  for (const char* name : {"wall_time_s", "ns_per_particle_step"})
    if (line.rfind(name, 0) == 0) return true;
  return false;
}

// Empty when `printed` (split in lines) shows what `shown` does; "..." skips any lines.
inline std::string output_difference(const std::vector<std::string>& shown, const std::vector<std::string>& printed) {
  std::size_t p = 0;
  for (std::size_t s = 0; s < shown.size(); ++s) {
    if (shown[s] == "...") {
      if (s + 1 == shown.size()) return {};
      // Skip to the line that matches the next shown one.
      while (p < printed.size() && !line_difference(shown[s + 1], printed[p]).empty()) ++p;
      continue;
    }
    if (p >= printed.size()) return "the output ends before the text's '" + shown[s] + "'";
    if (is_timing_line(shown[s])) {
      if (tokens(printed[p]).empty() || tokens(printed[p])[0].text != tokens(shown[s])[0].text)
        return "'" + printed[p] + "' where the text shows the timing '" + shown[s] + "'";
    } else if (std::string d = line_difference(shown[s], printed[p]); !d.empty()) {
      return d;
    }
    ++p;
  }
  while (p < printed.size() && printed[p].find_first_not_of(' ') == std::string::npos) ++p;
  if (p < printed.size()) return "the output goes on past the text: '" + printed[p] + "'";
  return {};
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  while (!out.empty() && out.back().find_first_not_of(' ') == std::string::npos) out.pop_back();
  return out;
}

}  // namespace hscell::doctest
