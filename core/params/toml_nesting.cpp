#include "core/params/toml_nesting.hpp"

#include <vector>

#include "core/common/error.hpp"

namespace mimic {

namespace {

/// The index just past the string that starts at text[i] (a quote), or text.size() if it does
/// not close. Multi-line strings (three quotes) span lines and end at the first run of three or
/// more quotes (a run of 4 or 5 ends with 1 or 2 quotes inside the string). Basic strings, single
/// and multi-line, honour backslash escapes (an escaped quote is no delimiter); literal strings
/// have none.
std::size_t skip_string(std::string_view text, std::size_t i, int& line) {
  const char q = text[i];
  const bool escapes = q == '"';
  const std::string delimiter(3, q);
  if (text.substr(i, 3) == delimiter) {  // multi-line
    for (std::size_t j = i + 3; j < text.size(); ++j) {
      if (text[j] == '\n') ++line;
      if (escapes && text[j] == '\\') {
        if (j + 1 < text.size() && text[j + 1] == '\n') ++line;
        ++j;
        continue;
      }
      if (text.substr(j, 3) == delimiter) {
        std::size_t k = j + 3;
        while (k < text.size() && text[k] == q && k < j + 5) ++k;
        return k;
      }
    }
    return text.size();
  }
  for (std::size_t j = i + 1; j < text.size(); ++j) {
    if (text[j] == '\n') return j;  // unterminated on its line: toml++ will say so
    if (escapes && text[j] == '\\') {
      if (j + 1 < text.size() && text[j + 1] == '\n') return j + 1;
      ++j;
      continue;
    }
    if (text[j] == q) return j + 1;
  }
  return text.size();
}

}  // namespace

void check_toml_nesting(std::string_view text, const std::string& origin, int max_depth) {
  std::vector<char> open;  // '[' arrays and '{' inline tables around the current position
  bool key = true;         // at a key (line start, or after '{' or ',' in an inline table)
  bool header = false;     // inside a [table] or [[array]] header
  int dots = 0;            // dotted parts of the current key or header so far
  int line = 1;
  const auto check = [&](int depth) {
    if (depth > max_depth)
      throw Error(origin + ":" + std::to_string(line) + ": TOML nests deeper than " +
                  std::to_string(max_depth) +
                  " levels (dotted keys, table headers, arrays and inline tables together); "
                  "refused before parsing");
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '"':
      case '\'':
        i = skip_string(text, i, line) - 1;
        break;
      case '#':
        while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
        break;
      case '\n':
        ++line;
        if (open.empty()) {
          key = true;
          header = false;
          dots = 0;
        }
        break;
      case '=':
        if (key) key = false;
        break;
      case '.':
        if (key || header) check(static_cast<int>(open.size()) + ++dots + 1);
        break;
      case '[':
        if (key && open.empty() && !header) {  // a table header [a.b] or [[a.b]]
          header = true;
          key = false;
          dots = 0;
          if (i + 1 < text.size() && text[i + 1] == '[') ++i;
        } else if (!header) {
          open.push_back('[');
          check(static_cast<int>(open.size()) + dots + 1);  // the key's parts, then the brackets
        }
        break;
      case '{':
        open.push_back('{');
        check(static_cast<int>(open.size()) + dots + 1);
        key = true;
        dots = 0;
        break;
      case ',':
        if (!open.empty() && open.back() == '{') {
          key = true;
          dots = 0;
        }
        break;
      case ']':
      case '}':
        if (header && open.empty()) break;  // the header's closing bracket(s)
        if (!open.empty()) open.pop_back();
        key = false;
        break;
      default:
        break;
    }
  }
}

}  // namespace mimic
