// A bound on how deeply a TOML text nests, checked before toml++ sees it (issue 14). toml++
// builds nested tables recursively: a dotted key of 40 000 parts (under 100 KB) or a
// [a.a.a...] header 100 000 deep overflows the stack inside the parser. mimic's pipelines,
// schemas, configurations and --set values nest a few levels; kMaxTomlNesting leaves room.
#pragma once

#include <string>
#include <string_view>

namespace mimic {

inline constexpr int kMaxTomlNesting = 64;

/// Throws Error("<origin>:<line>: TOML nests deeper than 64 levels ...") if a dotted key, a table
/// header, or arrays and inline tables (counted together, with the dotted keys inside them) go
/// deeper than max_depth. A lexical scan: strings (basic, literal, multi-line) and comments are
/// skipped, so dots in values ("1.5", "a.b") do not count. O(size of the text), no allocation
/// beyond the bracket stack.
void check_toml_nesting(std::string_view text, const std::string& origin,
                        int max_depth = kMaxTomlNesting);

}  // namespace mimic
