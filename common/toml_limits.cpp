#include "common/toml_limits.hpp"

#include <vector>

#include "common/input_error.hpp"

namespace hscell {
namespace {

// A lexical scan that knows just enough TOML to tell keys from values: strings (four kinds),
// comments, headers, key/value pairs, inline tables and arrays. Malformed text is left for the
// parser to report; only the depth is measured here.
class DepthScanner {
 public:
  DepthScanner(const std::string& text, const std::string& source) : t_(text), source_(source) {}

  void run() {
    bool line_start = true;  // at the first token of a top-level line: a key or a header
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
        if (nest_.empty()) line_start = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
        continue;
      }
      if (c == '#') {
        while (i_ < t_.size() && t_[i_] != '\n') ++i_;
        continue;
      }
      if (line_start && c == '[') {
        header();
        line_start = false;
        continue;
      }
      if (line_start || in_key_) {
        key();
        line_start = false;
        continue;
      }
      value_char(c);
    }
  }

 private:
  void limit(std::size_t depth) {
    if (depth > kMaxTomlDepth)
      throw_input_error(source_ + ":" + std::to_string(line_),
                        "tables nested " + std::to_string(depth) + " deep, more than the " + std::to_string(kMaxTomlDepth) +
                            " allowed");
  }

  // A quoted string starting at i_; leaves i_ after it. Newlines inside count lines.
  void string() {
    const char q = t_[i_];
    const bool multi = t_.compare(i_, 3, std::string(3, q)) == 0;
    i_ += multi ? 3 : 1;
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        ++line_;
        if (!multi) return;  // unterminated: the parser says so
      }
      if (c == '\\' && q == '"') {
        i_ += 2;
        continue;
      }
      if (c == q && (!multi || t_.compare(i_, 3, std::string(3, q)) == 0)) {
        i_ += multi ? 3 : 1;
        // A multi-line string may end with up to two more quotes.
        while (multi && i_ < t_.size() && t_[i_] == q) ++i_;
        return;
      }
      ++i_;
    }
  }

  // A dotted key up to '=' (or a header's ']'); returns its number of components.
  std::size_t dotted(char end) {
    std::size_t parts = 1;
    while (i_ < t_.size() && t_[i_] != end && t_[i_] != '\n') {
      const char c = t_[i_];
      if (c == '"' || c == '\'') {
        string();
        continue;
      }
      if (c == '.') limit(++parts);
      ++i_;
    }
    return parts;
  }

  void header() {
    const std::size_t scope = nest_.size();
    ++i_;
    if (i_ < t_.size() && t_[i_] == '[') ++i_;
    const std::size_t parts = dotted(']');
    table_depth_ = parts;
    limit(scope + parts);
    while (i_ < t_.size() && t_[i_] != '\n') ++i_;
  }

  void key() {
    const std::size_t parts = dotted('=');
    value_depth_ = (nest_.empty() ? table_depth_ : nest_.back().depth) + parts;
    limit(value_depth_);
    in_key_ = false;
    if (i_ < t_.size() && t_[i_] == '=') ++i_;
  }

  // Inside a value: an array or inline table opens one level below the key (or element) that
  // holds it.
  void value_char(char c) {
    if (c == '"' || c == '\'') {
      string();
      return;
    }
    if (c == '[' || c == '{') {
      nest_.push_back({c, value_depth_ + 1});
      limit(value_depth_ + 1);
      if (c == '{') in_key_ = true;
      else value_depth_ = nest_.back().depth;
    } else if ((c == ']' || c == '}') && !nest_.empty()) {
      nest_.pop_back();
      if (!nest_.empty()) value_depth_ = nest_.back().depth;
    } else if (c == ',' && !nest_.empty()) {
      if (nest_.back().open == '{') in_key_ = true;
      else value_depth_ = nest_.back().depth;
    }
    ++i_;
  }

  struct Open {
    char open;
    std::size_t depth;
  };

  const std::string& t_;
  const std::string& source_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t table_depth_ = 0;  // components of the last [header]
  std::size_t value_depth_ = 0;  // depth of the value being read
  bool in_key_ = false;
  std::vector<Open> nest_;
};

}  // namespace

void check_toml_limits(const std::string& text, const std::string& source) {
  if (text.size() > kMaxTomlBytes)
    throw_input_error(source, std::to_string(text.size()) + " bytes, more than the " + std::to_string(kMaxTomlBytes >> 20) +
                                  " MiB a TOML input may have");
  DepthScanner(text, source).run();
}

}  // namespace hscell
