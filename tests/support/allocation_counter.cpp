#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::int64_t> g_allocations{0};
std::atomic<int> g_active{0};
[[maybe_unused]] void note() {
  if (g_active.load(std::memory_order_relaxed) > 0)
    g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace mimic::test {
AllocationCounter::AllocationCounter() : start_(g_allocations.load()) { g_active.fetch_add(1); }
AllocationCounter::~AllocationCounter() { g_active.fetch_sub(1); }
std::int64_t AllocationCounter::count() const { return g_allocations.load() - start_; }
}  // namespace mimic::test

#if defined(MIMIC_SANITIZE_BUILD)

bool mimic::test::allocation_counting_available() { return false; }

#else

bool mimic::test::allocation_counting_available() { return true; }

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);

__attribute__((visibility("default"))) void* malloc(size_t n) {
  note();
  return __libc_malloc(n);
}
__attribute__((visibility("default"))) void* calloc(size_t n, size_t s) {
  note();
  return __libc_calloc(n, s);
}
__attribute__((visibility("default"))) void* realloc(void* p, size_t n) {
  note();
  return __libc_realloc(p, n);
}
__attribute__((visibility("default"))) void free(void* p) { __libc_free(p); }
}

__attribute__((visibility("default"))) void* operator new(std::size_t n) {
  note();
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((visibility("default"))) void* operator new[](std::size_t n) {
  return operator new(n);
}
__attribute__((visibility("default"))) void* operator new(std::size_t n, std::align_val_t a) {
  note();
  if (void* p = __libc_memalign(static_cast<std::size_t>(a), n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((visibility("default"))) void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
__attribute__((visibility("default"))) void operator delete(void* p) noexcept { __libc_free(p); }
__attribute__((visibility("default"))) void operator delete[](void* p) noexcept { __libc_free(p); }
__attribute__((visibility("default"))) void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
__attribute__((visibility("default"))) void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
__attribute__((visibility("default"))) void operator delete(void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
__attribute__((visibility("default"))) void operator delete[](void* p, std::align_val_t) noexcept {
  __libc_free(p);
}
__attribute__((visibility("default"))) void operator delete(void* p, std::size_t,
                                                            std::align_val_t) noexcept {
  __libc_free(p);
}
__attribute__((visibility("default"))) void operator delete[](void* p, std::size_t,
                                                              std::align_val_t) noexcept {
  __libc_free(p);
}

#endif
