#include "core/data/mat_structure.hpp"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {

namespace {

// Data types and array classes of the MAT 5 format.
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8,
  miINT16,
  miUINT16,
  miINT32,
  miUINT32,
  miSINGLE,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64,
  miMATRIX,
  miCOMPRESSED,
  miUTF8,
  miUTF16,
  miUTF32
};
enum : std::uint32_t {
  mxCELL = 1,
  mxSTRUCT,
  mxOBJECT,
  mxCHAR,
  mxSPARSE,
  mxDOUBLE,
  mxSINGLE,
  mxINT8,
  mxUINT8,
  mxINT16,
  mxUINT16,
  mxINT32,
  mxUINT32,
  mxINT64,
  mxUINT64
};

std::uint64_t type_size(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8:
    case miUTF8:
      return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
    case miUTF32:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

struct Element {
  std::uint32_t type = 0;
  std::uint64_t offset = 0;  ///< of the data, in the buffer
  std::uint64_t size = 0;    ///< bytes of data
  std::uint64_t next = 0;    ///< offset of the element after it
};

class Walker {
 public:
  Walker(std::string file, bool swap, const MatStructureLimits& limits)
      : file_(std::move(file)), swap_(swap), limits_(limits) {}

  /// The top-level elements of the file after its header.
  void file(const std::vector<unsigned char>& bytes) {
    std::uint64_t at = 128;
    while (at < bytes.size()) {
      if (bytes.size() - at < 8) fail(at, "a data element cut short (fewer than 8 bytes left)");
      const Element e = element(bytes, at, bytes.size(), /*top=*/true);
      if (e.type == miCOMPRESSED) {
        const std::vector<unsigned char> inflated = inflate(bytes, e);
        const Element m = element(inflated, 0, inflated.size(), true);
        if (m.type != miMATRIX) fail(e.offset, "a compressed element that does not hold a matrix");
        matrix(inflated, m, 0, "(compressed at byte " + std::to_string(e.offset) + ") ");
      } else if (e.type == miMATRIX) {
        matrix(bytes, e, 0, "");
      }
      at = e.next;
    }
  }

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw Error(file_ + ": not a valid MAT-file: " + what + " at byte " + std::to_string(at) +
                    " (checked before reading)",
                ErrorKind::argument);
  }

  std::uint32_t u32(const std::vector<unsigned char>& b, std::uint64_t at) const {
    std::uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }

  /// The element at `at`, inside [at, end).
  Element element(const std::vector<unsigned char>& b, std::uint64_t at, std::uint64_t end,
                  bool top) const {
    if (end < at || end - at < 8) fail(at, "a data element cut short");
    const std::uint32_t first = u32(b, at);
    Element e;
    if ((first >> 16) != 0 && !top) {  // small data element: 2-byte count, 2-byte type
      e.type = first & 0xffffu;
      e.size = first >> 16;
      e.offset = at + 4;
      if (e.size > 4) fail(at, "a small data element of " + std::to_string(e.size) + " bytes");
      e.next = at + 8;
      return e;
    }
    e.type = first;
    e.size = u32(b, at + 4);
    e.offset = at + 8;
    if (e.size > end - e.offset)
      fail(at, "an element of " + std::to_string(e.size) + " bytes where " +
                   std::to_string(end - e.offset) + " remain");
    // libmatio steps from a matrix to the next element by its byte count alone, which every
    // writer pads to 8 bytes: another count would make it read an element this check skipped.
    if (e.type == miMATRIX && e.size % 8 != 0)
      fail(at, "a matrix of " + std::to_string(e.size) + " bytes (not a multiple of 8)");
    // Data are padded to 8 bytes, except a compressed element's.
    const std::uint64_t padded = e.type == miCOMPRESSED ? e.size : (e.size + 7) / 8 * 8;
    e.next = std::min<std::uint64_t>(e.offset + padded, end);
    return e;
  }

  std::vector<unsigned char> inflate(const std::vector<unsigned char>& b, const Element& e) const {
    std::vector<unsigned char> out;
    z_stream z{};
    if (inflateInit(&z) != Z_OK) fail(e.offset, "zlib cannot start");
    z.next_in = const_cast<Bytef*>(b.data() + e.offset);
    z.avail_in =
        static_cast<uInt>(std::min<std::uint64_t>(e.size, std::numeric_limits<uInt>::max()));
    unsigned char chunk[1 << 16];
    int status = Z_OK;
    while (status == Z_OK) {
      z.next_out = chunk;
      z.avail_out = sizeof chunk;
      status = ::inflate(&z, Z_NO_FLUSH);
      if (status != Z_OK && status != Z_STREAM_END) break;
      out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
      if (out.size() > limits_.max_inflated_bytes) {
        inflateEnd(&z);
        fail(e.offset, "a compressed element that inflates beyond " +
                           std::to_string(limits_.max_inflated_bytes) + " bytes");
      }
      if (z.avail_in == 0 && status == Z_OK && z.avail_out != 0) break;  // input used up
    }
    inflateEnd(&z);
    if (status != Z_STREAM_END && out.empty())
      fail(e.offset, "a compressed element whose data zlib cannot inflate");
    return out;  // a stream cut short yields what it holds, then checked like any data
  }

  /// The sub-elements of a matrix, in order.
  void matrix(const std::vector<unsigned char>& b, const Element& m, int depth,
              const std::string& where) {
    if (depth > limits_.max_depth)
      fail(m.offset,
           where + "cells or structs nested deeper than " + std::to_string(limits_.max_depth));
    if (m.size == 0) return;  // an empty matrix
    const std::uint64_t end = m.offset + m.size;
    const Element flags = element(b, m.offset, end, false);
    if (flags.type != miUINT32 || flags.size != 8) fail(m.offset, where + "bad array flags");
    const std::uint32_t cls = u32(b, flags.offset) & 0xffu;
    const Element dims = element(b, flags.next, end, false);
    if (dims.type != miINT32 || dims.size < 8 || dims.size % 4 != 0)
      fail(flags.next, where + "bad array dimensions");
    std::uint64_t count = 1;
    for (std::uint64_t k = 0; k < dims.size / 4; ++k) {
      const auto d = static_cast<std::int32_t>(u32(b, dims.offset + 4 * k));
      if (d < 0) fail(dims.offset, where + "a negative dimension");
      if (d != 0 &&
          count > std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(d))
        fail(dims.offset, where + "dimensions whose product overflows");
      count *= static_cast<std::uint64_t>(d);
    }
    const Element name = element(b, dims.next, end, false);
    if (name.type != miINT8) fail(dims.next, where + "bad array name");
    std::uint64_t at = name.next;
    auto children = [&](std::uint64_t n) {
      // Every child holds at least its 8-byte tag: more children than bytes cannot be.
      if (n > (end - std::min(at, end)) / 8)
        fail(at, where + std::to_string(n) + " elements that cannot fit");
      for (std::uint64_t k = 0; k < n; ++k) {
        const Element c = element(b, at, end, false);
        if (c.type != miMATRIX) fail(at, where + "a cell or field that is not a matrix");
        matrix(b, c, depth + 1, where);
        at = c.next;
      }
    };
    switch (cls) {
      case mxCELL:
        children(count);
        break;
      case mxSTRUCT: {
        // Always the packed 8-byte form, which is how libmatio reads it.
        const Element length = element(b, at, end, false);
        if (length.type != miINT32 || length.size != 4 || length.next != at + 8)
          fail(at, where + "bad field-name length");
        const std::uint32_t len = u32(b, length.offset);
        const Element names = element(b, length.next, end, false);
        if (names.type != miINT8 || (len == 0 && names.size != 0) ||
            (len != 0 && names.size % len != 0))
          fail(length.next, where + "bad field names");
        const std::uint64_t fields = len == 0 ? 0 : names.size / len;
        at = names.next;
        if (fields != 0 && count > std::numeric_limits<std::uint64_t>::max() / fields)
          fail(at, where + "a struct too large");
        children(count * fields);
        break;
      }
      case mxCHAR:  // UTF-8 text holds more bytes than characters: its bounds are checked only
        break;
      case mxDOUBLE:
      case mxSINGLE:
      case mxINT8:
      case mxUINT8:
      case mxINT16:
      case mxUINT16:
      case mxINT32:
      case mxUINT32:
      case mxINT64:
      case mxUINT64: {
        const bool complex = (u32(b, flags.offset) & 0x0800u) != 0;
        for (int part = 0; part < (complex ? 2 : 1); ++part) {
          const Element data = element(b, at, end, false);
          const std::uint64_t size = type_size(data.type);
          if (size == 0)
            fail(at, where + "numeric data of unknown type " + std::to_string(data.type));
          if (count > data.size / size || count * size != data.size)
            fail(at, where + "an array of " + std::to_string(count) + " elements with " +
                         std::to_string(data.size) + " bytes of data");
          at = data.next;
        }
        break;
      }
      default:
        break;  // sparse, object, function handles: left to the reader, within their bytes
    }
  }

  std::string file_;
  bool swap_;
  MatStructureLimits limits_;
};

}  // namespace

void check_mat_structure(const std::filesystem::path& path, const MatStructureLimits& limits) {
  std::error_code ec;
  const std::uintmax_t length = std::filesystem::file_size(path, ec);
  if (ec) return;  // the reader reports what is wrong with the file
  std::vector<unsigned char> bytes(static_cast<std::size_t>(length));
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(length))) return;
  if (bytes.size() < 128) return;  // not a MAT 5 file: the reader says what it is
  const std::string_view endian(reinterpret_cast<const char*>(bytes.data()) + 126, 2);
  if (endian != "IM" && endian != "MI") return;
  const bool swap = endian == "MI";  // written big-endian (this host is little-endian)
  // The version, 0x0100, as the file's byte order stores it; MAT 7.3 (HDF5) has 0x0200.
  const auto version = static_cast<std::uint16_t>(bytes[124] | (bytes[125] << 8));
  if (version != (swap ? 0x0001 : 0x0100)) return;
  Walker(path.string(), swap, limits).file(bytes);
}

}  // namespace mimic
