// Fuzz target: the field-by-field checks of a library's factory, descriptors and api tables
// (core/runtime/plugin_descriptor_checks.hpp). The input decides every field of a factory built
// here: versions, sizes, the plugin count, each descriptor's kind, its strings (fuzzed text,
// overlong, null, running into an unmapped page, or a wild address) and each pointer (valid,
// null, a wild address, heap memory no loaded object holds). Whatever the input, the checks
// must refuse it with a message or accept it, never follow a pointer they could not read; what
// they accept comes through the valid factory, one plugin per descriptor, with well-formed ids.
#include <fuzzer/FuzzedDataProvider.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "core/runtime/plugin_descriptor_checks.hpp"
#include "fuzz_support.hpp"

namespace {

const void* const kWild = reinterpret_cast<const void*>(std::uintptr_t{0x10});

// The last bytes of a mapped page whose next page is unmapped, all 'x': a string without its
// NUL there runs into memory that cannot be read.
const char* page_edge() {
  static const char* edge = [] {
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    void* p = ::mmap(nullptr, 2 * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return static_cast<const char*>(nullptr);
    char* base = static_cast<char*>(p);
    std::memset(base, 'x', page);
    ::munmap(base + page, page);
    return static_cast<const char*>(base + page);
  }();
  return edge;
}

// The factory being checked, reached by its count and descriptor functions (C function pointers
// carry no context).
struct Fake {
  uint32_t count = 0;
  std::vector<const mimic_plugin*> descriptors;
  std::deque<mimic_plugin> plugins;
  std::deque<std::string> strings;
  std::deque<std::vector<const void*>> api_tables;  // struct_size in the first slot
  std::vector<char> heap = std::vector<char>(256, 'h');
};
Fake* current = nullptr;

uint32_t count() { return current->count; }
const mimic_plugin* descriptor(uint32_t i) {
  return i < current->descriptors.size() ? current->descriptors[i] : nullptr;
}
mimic_status create(mimic_kind, const char*, const mimic_host*, const char*, void** self,
                    mimic_error*) {
  *self = nullptr;
  return MIMIC_OK;
}
void api_function() {}

const char* fuzzed_string(FuzzedDataProvider& in, Fake& fake) {
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0:
      return nullptr;
    case 1:
      return static_cast<const char*>(kWild);
    case 2:
      return page_edge() ? page_edge() - in.ConsumeIntegralInRange<int>(1, 64) : nullptr;
    case 3:
      return fake.strings.emplace_back(in.ConsumeIntegralInRange<std::size_t>(60, 5000), 'a')
          .c_str();
    default:
      return fake.strings.emplace_back(in.ConsumeRandomLengthString(80)).c_str();
  }
}

// Mostly the valid pointer, else null, a wild address, or heap memory.
template <class Pointer>
Pointer fuzzed_pointer(FuzzedDataProvider& in, Pointer valid, Fake& fake) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return nullptr;
    case 1:
      return reinterpret_cast<Pointer>(const_cast<void*>(kWild));
    case 2:
      return reinterpret_cast<Pointer>(fake.heap.data());
    default:
      return valid;
  }
}

const void* fuzzed_api(FuzzedDataProvider& in, Fake& fake) {
  // A table of struct_size and up to 12 function slots, each valid, null, wild or heap.
  auto& table = fake.api_tables.emplace_back();
  const auto size = in.ConsumeIntegralInRange<uint32_t>(0, 13 * sizeof(void*));
  table.push_back(reinterpret_cast<const void*>(std::uintptr_t{size}));
  for (int k = 0; k < 12; ++k)
    table.push_back(fuzzed_pointer(in, reinterpret_cast<const void*>(&api_function), fake));
  return fuzzed_pointer(in, static_cast<const void*>(table.data()), fake);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  Fake fake;
  current = &fake;
  mimic_library library{};
  library.abi_major = in.ConsumeBool() ? MIMIC_ABI_MAJOR : in.ConsumeIntegral<uint32_t>();
  library.abi_minor = in.ConsumeIntegralInRange<uint32_t>(0, 9);
  library.struct_size = in.ConsumeBool() ? sizeof(mimic_library) : in.ConsumeIntegral<uint32_t>();
  library.count = fuzzed_pointer(in, &count, fake);
  library.descriptor = fuzzed_pointer(in, &descriptor, fake);
  library.create = fuzzed_pointer(in, &create, fake);
  fake.count =
      in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, 4) : in.ConsumeIntegral<uint32_t>();
  for (uint32_t i = 0; i < fake.count && i < 4; ++i) {
    mimic_plugin& p = fake.plugins.emplace_back();
    p.struct_size = in.ConsumeBool() ? sizeof(mimic_plugin) : in.ConsumeIntegral<uint32_t>();
    p.kind = in.ConsumeIntegralInRange<int32_t>(0, 4);
    p.id = fuzzed_string(in, fake);
    p.version = fuzzed_string(in, fake);
    p.summary = fuzzed_string(in, fake);
    p.params_toml = fuzzed_string(in, fake);
    p.provides = in.ConsumeIntegral<uint64_t>();
    p.needs = in.ConsumeIntegral<uint64_t>();
    p.api = fuzzed_api(in, fake);
    fake.descriptors.push_back(fuzzed_pointer(in, static_cast<const mimic_plugin*>(&p), fake));
  }
  const mimic_library* factory =
      fuzzed_pointer(in, static_cast<const mimic_library*>(&library), fake);
  std::vector<std::shared_ptr<const mimic::Plugin>> plugins;
  if (mimic::fuzz::expect_only_mimic_errors(
          [&] { plugins = mimic::checked_plugins(factory, "fuzz.so", nullptr); })) {
    // Accepted: only through the valid factory, one plugin per descriptor, ids well formed.
    MIMIC_FUZZ_ASSERT_TRUE(factory == &library, "a wild factory was accepted");
    MIMIC_FUZZ_ASSERT_TRUE(plugins.size() == fake.count, "a plugin count the factory did not give");
    for (const auto& p : plugins) {
      MIMIC_FUZZ_ASSERT_TRUE(!p->id.empty() && p->id.size() <= 64, "an id of a bad length");
      for (const char c : p->id)
        MIMIC_FUZZ_ASSERT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_',
                               "an id outside [a-z0-9_]");
    }
  }
  current = nullptr;
  return 0;
}
