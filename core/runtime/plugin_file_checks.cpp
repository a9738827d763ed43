#include "core/runtime/plugin_file_checks.hpp"

#include <elf.h>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "mimic/plugin.h"

namespace mimic {

namespace fs = std::filesystem;

namespace {

#if defined(__x86_64__)
constexpr std::uint16_t kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr std::uint16_t kMachine = EM_AARCH64;
#else
constexpr std::uint16_t kMachine = EM_NONE;  // not checked
#endif

/// The whole file, bounded: a plugin larger than this is refused before it is read.
constexpr std::uintmax_t kMaxPluginBytes = 1ull << 30;

/// Reads a T at `offset`, if it lies inside the bytes.
template <class T>
bool read_at(const std::vector<char>& bytes, std::uint64_t offset, T& out) {
  if (offset > bytes.size() || bytes.size() - offset < sizeof(T)) return false;
  std::memcpy(&out, bytes.data() + offset, sizeof(T));
  return true;
}

/// Does [offset, offset + count * size) lie inside a file of `length` bytes?
bool inside(std::uint64_t offset, std::uint64_t count, std::uint64_t size, std::uint64_t length) {
  if (size != 0 && count > (length / size)) return false;
  const std::uint64_t bytes = count * size;
  return offset <= length && bytes <= length - offset;
}

std::string octal(unsigned mode) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "%04o", mode & 07777u);
  return buffer;
}

/// Is `gid` the user's own private group (named as the user, with no other member), as Debian
/// and Ubuntu create for every user? Then group-write is the user's alone, as ssh accepts.
bool private_group(gid_t gid) {
  const passwd* pw = ::getpwuid(::geteuid());
  const group* gr = ::getgrgid(gid);
  if (!pw || !gr || pw->pw_gid != gid || std::strcmp(pw->pw_name, gr->gr_name) != 0) return false;
  for (char** m = gr->gr_mem; m && *m; ++m)
    if (std::strcmp(*m, pw->pw_name) != 0) return false;
  return true;
}

void check_one(const fs::path& p, const char* what, const fs::path& file) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return;  // reported by the loader as missing
  const bool group = (st.st_mode & S_IWGRP) != 0 && !private_group(st.st_gid),
             others = (st.st_mode & S_IWOTH) != 0;
  const std::string fix =
      "; fix it (chmod go-w " + p.string() + ") or pass --allow-unsafe-plugins to load it anyway";
  if (group || others)
    throw Error(file.string() + ": refusing to load the plugin: its " + what + " " + p.string() +
                    " is writable by " +
                    (group && others ? "group and others"
                     : group         ? "group"
                                     : "others") +
                    " (mode " + octal(st.st_mode) +
                    "), so anyone who can write there can run "
                    "code as you" +
                    fix,
                ErrorKind::io);
  if (st.st_uid != ::geteuid() && st.st_uid != 0)
    throw Error(file.string() + ": refusing to load the plugin: its " + what + " " + p.string() +
                    " belongs to user " + std::to_string(st.st_uid) +
                    ", neither you nor root; fix it (chown) or pass --allow-unsafe-plugins to "
                    "load it anyway",
                ErrorKind::io);
}

}  // namespace

void check_plugin_permissions(const fs::path& file) {
  std::error_code ec;
  const fs::path given = fs::absolute(file, ec);
  const fs::path canonical = fs::weakly_canonical(given, ec);
  check_one(canonical, "file", file);
  check_one(canonical.parent_path(), "folder", file);
  // dlopen opens the path as given: where it is a link, whoever may write the link's folder may
  // point it elsewhere, so that folder must be as safe as the file's.
  if (given.lexically_normal().parent_path() != canonical.parent_path())
    check_one(given.lexically_normal().parent_path(), "folder", file);
}

void check_plugin_file(const fs::path& file) {
  const std::string where = file.string() + ": not a loadable plugin: ";
  std::error_code ec;
  const std::uintmax_t length = fs::file_size(file, ec);
  if (ec) throw Error(file.string() + ": cannot read the plugin file", ErrorKind::io);
  if (length > kMaxPluginBytes)
    throw Error(where + "larger than 1 GiB (" + std::to_string(length) + " bytes)", ErrorKind::io);
  std::vector<char> bytes(static_cast<std::size_t>(length));
  std::ifstream in(file, std::ios::binary);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(length)))
    throw Error(file.string() + ": cannot read the plugin file", ErrorKind::io);

  if (length < SELFMAG || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0)
    throw Error(where + "not an ELF file (no shared library)", ErrorKind::io);
  Elf64_Ehdr h{};
  if (!read_at(bytes, 0, h))
    throw Error(where + "truncated ELF header (" + std::to_string(length) + " bytes)",
                ErrorKind::io);
  if (h.e_ident[EI_CLASS] != ELFCLASS64)
    throw Error(where + "not a 64-bit ELF file", ErrorKind::io);
  const unsigned char data = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;
  if (h.e_ident[EI_DATA] != data) throw Error(where + "the wrong byte order", ErrorKind::io);
  if (h.e_type != ET_DYN)
    throw Error(where + "not a shared library (ELF type " + std::to_string(h.e_type) + ")",
                ErrorKind::io);
  if (kMachine != EM_NONE && h.e_machine != kMachine)
    throw Error(where + "built for another machine (ELF machine " + std::to_string(h.e_machine) +
                    ", this host " + std::to_string(kMachine) + ")",
                ErrorKind::io);
  if (h.e_phentsize != sizeof(Elf64_Phdr) || h.e_phnum == 0 ||
      !inside(h.e_phoff, h.e_phnum, sizeof(Elf64_Phdr), length))
    throw Error(where + "truncated or corrupt (program headers outside the file)", ErrorKind::io);
  for (std::uint16_t i = 0; i < h.e_phnum; ++i) {
    Elf64_Phdr ph{};
    read_at(bytes, h.e_phoff + std::uint64_t{i} * sizeof(Elf64_Phdr), ph);
    if (ph.p_type == PT_LOAD && !inside(ph.p_offset, 1, ph.p_filesz, length))
      throw Error(where + "truncated or corrupt (segment " + std::to_string(i) + " ends at byte " +
                      std::to_string(ph.p_offset + ph.p_filesz) + " of " + std::to_string(length) +
                      ")",
                  ErrorKind::io);
  }
  if (h.e_shnum == 0) return;  // section headers stripped: the entry symbol is left to dlopen
  if (h.e_shentsize != sizeof(Elf64_Shdr) ||
      !inside(h.e_shoff, h.e_shnum, sizeof(Elf64_Shdr), length))
    throw Error(where + "truncated or corrupt (section headers outside the file)", ErrorKind::io);
  auto section = [&](std::uint32_t i) {
    Elf64_Shdr s{};
    read_at(bytes, h.e_shoff + std::uint64_t{i} * sizeof(Elf64_Shdr), s);
    return s;
  };
  for (std::uint16_t i = 0; i < h.e_shnum; ++i) {
    const Elf64_Shdr sym = section(i);
    if (sym.sh_type != SHT_DYNSYM) continue;
    if (sym.sh_entsize != sizeof(Elf64_Sym) || sym.sh_link >= h.e_shnum ||
        !inside(sym.sh_offset, 1, sym.sh_size, length))
      throw Error(where + "corrupt dynamic symbol table", ErrorKind::io);
    const Elf64_Shdr str = section(sym.sh_link);
    if (str.sh_type != SHT_STRTAB || !inside(str.sh_offset, 1, str.sh_size, length))
      throw Error(where + "corrupt dynamic string table", ErrorKind::io);
    const std::string_view wanted = MIMIC_PLUGIN_ENTRY_SYMBOL;
    for (std::uint64_t k = 0; k < sym.sh_size / sizeof(Elf64_Sym); ++k) {
      Elf64_Sym s{};
      read_at(bytes, sym.sh_offset + k * sizeof(Elf64_Sym), s);
      if (s.st_shndx == SHN_UNDEF || s.st_name >= str.sh_size) continue;
      const char* name = bytes.data() + str.sh_offset + s.st_name;
      const std::size_t room = static_cast<std::size_t>(str.sh_size - s.st_name);
      if (::strnlen(name, room) == wanted.size() &&
          wanted == std::string_view(name, wanted.size()) && ELF64_ST_TYPE(s.st_info) == STT_FUNC &&
          (ELF64_ST_BIND(s.st_info) == STB_GLOBAL || ELF64_ST_BIND(s.st_info) == STB_WEAK))
        return;
    }
    throw Error(
        file.string() + ": not a mimic plugin: no exported symbol '" + std::string(wanted) + "'",
        ErrorKind::io);
  }
  throw Error(where + "no dynamic symbol table", ErrorKind::io);
}

}  // namespace mimic
