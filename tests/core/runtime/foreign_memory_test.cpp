// Reading memory behind untrusted pointers (foreign_memory.hpp).
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "core/runtime/foreign_memory.hpp"

namespace {

// Two pages, the second unmapped again: the end of the first is the edge of readable memory.
struct PageEdge {
  std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  char* base = nullptr;
  PageEdge() {
    void* p = ::mmap(nullptr, 2 * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    base = static_cast<char*>(p);
    ::munmap(base + page, page);
  }
  ~PageEdge() {
    if (base) ::munmap(base, page);
  }
  char* edge() const { return base + page; }
};

void marker() {}

}  // namespace

TEST(ForeignMemory, ReadsWhatIsMappedAndRefusesWhatIsNot) {
  const PageEdge pages;
  ASSERT_NE(pages.base, nullptr);
  std::memset(pages.base, 'a', pages.page);
  char out[16] = {};
  EXPECT_TRUE(mimic::read_foreign(pages.edge() - 8, out, 8));
  EXPECT_EQ(std::string(out, 8), "aaaaaaaa");
  // One byte over the edge, the next page, null, the first page of memory.
  EXPECT_FALSE(mimic::read_foreign(pages.edge() - 8, out, 9));
  EXPECT_FALSE(mimic::read_foreign(pages.edge(), out, 1));
  EXPECT_FALSE(mimic::read_foreign(nullptr, out, 1));
  EXPECT_FALSE(mimic::read_foreign(reinterpret_cast<const void*>(std::uintptr_t{0x10}), out, 1));
}

TEST(ForeignMemory, AStringEndingAtTheEdgeOfMappedMemoryIsReadWhole) {
  const PageEdge pages;
  ASSERT_NE(pages.base, nullptr);
  std::memset(pages.base, 'b', pages.page);
  pages.edge()[-1] = '\0';  // "bbb...b" filling the page up to its last byte
  using Status = mimic::ForeignString::Status;
  const auto whole = mimic::read_foreign_string(pages.base, pages.page);
  ASSERT_EQ(whole.status, Status::ok);
  EXPECT_EQ(whole.text, std::string(pages.page - 1, 'b'));
  EXPECT_EQ(mimic::read_foreign_string(pages.base, 100).status, Status::too_long);
  // Without its NUL the string runs into the unmapped page.
  pages.edge()[-1] = 'b';
  EXPECT_EQ(mimic::read_foreign_string(pages.edge() - 5, 1000).status, Status::unreadable);
  EXPECT_EQ(mimic::read_foreign_string(nullptr, 10).status, Status::null);
}

TEST(ForeignMemory, AFunctionPointerMustLieInALoadedObject) {
  EXPECT_TRUE(mimic::in_loaded_object(reinterpret_cast<const void*>(&marker)));
  EXPECT_FALSE(mimic::in_loaded_object(reinterpret_cast<const void*>(std::uintptr_t{0x10})));
  EXPECT_FALSE(mimic::in_loaded_object(nullptr));
  // Heap memory is inside no object.
  std::string heap(100, 'x');
  EXPECT_FALSE(mimic::in_loaded_object(heap.data()));
}
