#include "core/runtime/foreign_memory.hpp"

#include <dlfcn.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace mimic {

namespace {

enum class Copy { done, fault, unsupported };

// One process_vm_readv(2) of this process's own memory: EFAULT for an unreadable address.
Copy copy_own_memory(const void* p, void* out, std::size_t n) {
  iovec local{out, n};
  iovec remote{const_cast<void*>(p), n};
  const ssize_t got = ::process_vm_readv(::getpid(), &local, 1, &remote, 1, 0);
  if (got == static_cast<ssize_t>(n)) return Copy::done;
  // The kernel or a seccomp filter refusing the call itself; anything else (EFAULT, a short
  // read where the range runs into a hole) is memory that cannot be read.
  if (got < 0 && (errno == ENOSYS || errno == EPERM)) return Copy::unsupported;
  return Copy::fault;
}

std::size_t page_size() {
  static const std::size_t size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  return size;
}

}  // namespace

bool read_foreign(const void* p, void* out, std::size_t n) {
  if (!p) return false;
  if (n == 0) return true;
  switch (copy_own_memory(p, out, n)) {
    case Copy::done:
      return true;
    case Copy::fault:
      return false;
    case Copy::unsupported:
      break;
  }
  std::memcpy(out, p, n);
  return true;
}

ForeignString read_foreign_string(const char* p, std::size_t max_length) {
  ForeignString s;
  if (!p) return s;
  // Page by page: a short string at the end of the last mapped page is readable although the
  // next page is not.
  char chunk[4096];
  const char* at = p;
  for (;;) {
    const auto address = reinterpret_cast<std::uintptr_t>(at);
    std::size_t n = page_size() - address % page_size();
    if (n > sizeof chunk) n = sizeof chunk;
    if (!read_foreign(at, chunk, n)) {
      s.status = ForeignString::Status::unreadable;
      s.text.clear();
      return s;
    }
    const void* nul = std::memchr(chunk, '\0', n);
    const std::size_t used =
        nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - chunk) : n;
    if (s.text.size() + used > max_length) {
      s.status = ForeignString::Status::too_long;
      s.text.clear();
      return s;
    }
    s.text.append(chunk, used);
    if (nul) {
      s.status = ForeignString::Status::ok;
      return s;
    }
    at += n;
  }
}

bool in_loaded_object(const void* p) {
  if (!p) return false;
  Dl_info info{};
  return ::dladdr(p, &info) != 0 && info.dli_fbase != nullptr;
}

}  // namespace mimic
