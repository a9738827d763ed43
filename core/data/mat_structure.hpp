// The structure of a MATLAB 5 MAT-file checked against the file's length before libmatio reads
// it (issue 14, item 2). libmatio trusts the sizes written in the file: one size field changed
// in a 359 KB LASA file made it allocate over 4 GB, and one changed byte in an uncompressed file
// made its struct-field lookup read out of bounds and crash.
//
// The format (MathWorks, "MAT-File Format", 2022, ch. 1): a 128-byte header, then data elements,
// each an 8-byte tag (type, byte count; or the 4-byte "small element" form) and its data padded to
// 8 bytes. A miCOMPRESSED element holds one zlib stream that inflates to a miMATRIX element. A
// miMATRIX holds its array flags (class), dimensions, name and, by class: the numeric data (real,
// then imaginary), the cells (each a miMATRIX), or the struct's field-name length, names and one
// miMATRIX per element and field; sparse arrays their ir, jc and data.
//
// check_mat_structure walks every element: each byte count must fit in its parent (the file,
// the inflated stream, the enclosing matrix), a numeric array's data must hold exactly the
// product of its dimensions (computed without overflow) in the stored type, a cell or struct
// must hold as many matrices as its dimensions (and fields) say, nesting is bounded, and the
// inflated size of a compressed element is bounded. MAT v7.3 files (HDF5) are not checked here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace mimic {

struct MatStructureLimits {
  std::uint64_t max_inflated_bytes = 1ull << 30;  ///< per compressed element
  int max_depth = 32;                             ///< nested cells and structs
};

/// Throws mimic::Error (argument) naming the file, the byte offset and what is inconsistent.
/// Files that are not MATLAB 5 MAT-files (another header) are left to the reader.
void check_mat_structure(const std::filesystem::path& file, const MatStructureLimits& limits = {});

}  // namespace mimic
