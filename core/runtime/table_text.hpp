// Text for the tables the host writes (results.csv, summary.csv, ranking.*, comparison.*): a CSV
// field and its reader, a Markdown table cell, a short number.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {

/// A CSV field: quoted (quotes doubled) where it holds a comma or a quote; line ends become
/// spaces, so a row is one line.
inline std::string csv_field(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// Text for a Markdown table cell: '|' escaped, line ends as spaces.
inline std::string markdown_cell(const std::string& s) {
  std::string out;
  for (const char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' || c == '\r' ? " " : std::string(1, c);
  return out;
}

/// One line of CSV as csv_field writes it: fields split at commas outside quotes, doubled
/// quotes read as one. Throws mimic::Error (io) naming `where` on an unterminated quote.
inline std::vector<std::string> csv_split(const std::string& line, const std::string& where) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  if (quoted) throw Error(where + ": a quoted field does not end", ErrorKind::io);
  return out;
}

/// A number for a table cell, to 4 significant digits.
inline std::string short_number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", v);
  return s;
}

/// A number for a results file: the shortest text that reads back as the same double
/// (0.006068975, not 0.0060689749999999999).
inline std::string exact_number(double v) {
  char s[32];
  const auto end = std::to_chars(s, s + sizeof s, v).ptr;
  return std::string(s, end);
}

}  // namespace mimic
