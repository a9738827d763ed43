#include <cstring>

#include "core/sdk/boundary.hpp"

namespace mimic::sdk {

namespace {
// The registrations of this library (one set per .so, filled by its entry on first call).
const Registration* g_items = nullptr;
uint32_t g_count = 0;
}  // namespace

const mimic_library* library_table(const Registration* items, uint32_t count) noexcept {
  g_items = items;
  g_count = count;
  static const mimic_library library = {
      MIMIC_ABI_MAJOR,
      MIMIC_ABI_MINOR,
      sizeof(mimic_library),
      [] { return g_count; },
      [](uint32_t index) -> const mimic_plugin* {
        return index < g_count ? &g_items[index].descriptor : nullptr;
      },
      [](mimic_kind kind, const char* id, const mimic_host* host, const char* config, void** self,
         mimic_error* err) -> mimic_status {
        for (uint32_t i = 0; id && i < g_count; ++i)
          if (g_items[i].descriptor.kind == kind && std::strcmp(g_items[i].descriptor.id, id) == 0)
            return g_items[i].create(host, config, self, err);
        set_error(err, id ? id : "(null)",
                  "create: this library holds no plugin of that kind and id");
        return MIMIC_E_ARGUMENT;
      }};
  return &library;
}

}  // namespace mimic::sdk
