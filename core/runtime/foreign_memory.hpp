// Reading memory a plugin points to without trusting the pointer (issue 14, item 3: a
// descriptor with a wild `id` or `api` pointer crashed the host). Every pointer a library's
// factory, descriptors and api tables hand over is read through process_vm_readv(2) on this
// process: an unmapped or unreadable address is an EFAULT returned, not a SIGSEGV, so the loader
// can name the field instead of dying. Where the kernel refuses the call itself (a seccomp
// filter that forbids it), reads fall back to plain copies: the check is then the child process
// that opens every library first (plugin_probe.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace mimic {

/// Copies the n bytes at p into out; false when any of them cannot be read (p null included).
bool read_foreign(const void* p, void* out, std::size_t n);

/// What reading a C string behind an untrusted pointer gave.
struct ForeignString {
  enum class Status { ok, null, unreadable, too_long } status = Status::null;
  std::string text;  ///< the string without its NUL, when ok
};
/// The NUL-terminated string at p if it is readable and at most max_length bytes long.
ForeignString read_foreign_string(const char* p, std::size_t max_length);

/// True when p lies inside an object this process has loaded (the executable or a shared
/// library, by dladdr(3)): the plausibility check of a function pointer before it is called.
bool in_loaded_object(const void* p);

}  // namespace mimic
