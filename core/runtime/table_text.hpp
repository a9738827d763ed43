// Text for the tables the host writes (results.csv, summary.csv, ranking.*, comparison.*): a CSV
// field and a Markdown table cell.
#pragma once

#include <algorithm>
#include <string>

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

}  // namespace mimic
