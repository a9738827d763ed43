#include "core/runtime/plugin_descriptor_checks.hpp"

#include <cstddef>
#include <cstring>

#include "core/common/error.hpp"
#include "core/runtime/foreign_memory.hpp"

namespace mimic {

namespace {

// The sizes of the version-2.0 structs, frozen as "up to the last member of 2.0": a plugin
// of a later minor has larger structs and still loads; a smaller one is malformed.
constexpr uint32_t kLibrarySize20 = offsetof(mimic_library, create) + sizeof(void*);
constexpr uint32_t kPluginSize20 = offsetof(mimic_plugin, api) + sizeof(void*);
constexpr uint32_t kEncoderApiSize20 = offsetof(mimic_encoder_api, info) + sizeof(void*);
constexpr uint32_t kControllerApiSize20 = offsetof(mimic_controller_api, step) + sizeof(void*);
constexpr uint32_t kRobotApiSize20 = offsetof(mimic_robot_api, apply) + sizeof(void*);

// The handles (handles.cpp) bind a whole api table of this host's size: a table of a later
// minor that grew would need them to honour its struct_size first.
static_assert(sizeof(mimic_encoder_api) == kEncoderApiSize20);
static_assert(sizeof(mimic_controller_api) == kControllerApiSize20);
static_assert(sizeof(mimic_robot_api) == kRobotApiSize20);

// The longest strings a descriptor may hold (bytes, without the NUL).
constexpr std::size_t kMaxIdLength = 64;
constexpr std::size_t kMaxVersionLength = 64;
constexpr std::size_t kMaxSummaryLength = 4096;
constexpr std::size_t kMaxParamsLength = std::size_t{1} << 20;
// More plugins than any library needs: a count beyond it is a wild value.
constexpr uint32_t kMaxPluginsPerLibrary = 1024;

std::string version_string(uint32_t major, uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

// A descriptor string: empty when null and `optional`, else an error naming the field.
std::string string_field(const char* p, std::size_t max_length, bool optional,
                         const std::string& at, const char* field) {
  const ForeignString s = read_foreign_string(p, max_length);
  switch (s.status) {
    case ForeignString::Status::ok:
      return s.text;
    case ForeignString::Status::null:
      if (optional) return {};
      throw Error(at + ": descriptor has no " + field);
    case ForeignString::Status::unreadable:
      throw Error(at + ": descriptor's " + field + " points to memory that cannot be read");
    case ForeignString::Status::too_long:
      break;
  }
  throw Error(at + ": descriptor's " + field + " is longer than " + std::to_string(max_length) +
              " bytes");
}

// The head of an api table: its size, and the functions of every kind's table.
template <class Api>
Api read_api(const void* api, uint32_t size20, const std::string& where) {
  Api a{};
  if (!read_foreign(api, &a.struct_size, sizeof a.struct_size))
    throw Error(where + ": api table points to memory that cannot be read");
  if (a.struct_size < size20)
    throw Error(where + ": api table lacks the fields of ABI 2.0 (struct too small, " +
                std::to_string(a.struct_size) + " bytes)");
  // The fields this host knows, of a table that may be longer (a later minor).
  const std::size_t known = a.struct_size < sizeof(Api) ? a.struct_size : sizeof(Api);
  const uint32_t declared = a.struct_size;
  if (!read_foreign(api, &a, known))
    throw Error(where + ": api table of " + std::to_string(declared) +
                " bytes runs into memory that cannot be read");
  a.struct_size = declared;
  // Every member after struct_size is a function pointer: null (optional ones) or inside a
  // loaded object.
  const std::size_t first = offsetof(Api, destroy);
  for (std::size_t at = first; at + sizeof(void*) <= known; at += sizeof(void*)) {
    const void* fn = nullptr;
    std::memcpy(&fn, reinterpret_cast<const char*>(&a) + at, sizeof fn);
    if (fn && !in_loaded_object(fn))
      throw Error(where + ": api table's function " +
                  std::to_string((at - first) / sizeof(void*) + 1) +
                  " points outside every loaded library");
  }
  return a;
}

void check_api(const Plugin& p, const void* api) {
  const std::string where = p.path.string() + ": plugin '" + p.id + "'";
  auto need = [&](bool ok, const char* what) {
    if (!ok) throw Error(where + ": api table lacks " + std::string(what));
  };
  switch (p.kind) {
    case MIMIC_KIND_ENCODER: {
      const auto a = read_api<mimic_encoder_api>(api, kEncoderApiSize20, where);
      need(a.destroy && a.get_extension && a.capabilities && a.fit && a.reset && a.step && a.save &&
               a.load && a.inspect && a.info,
           "a required function (destroy, get_extension, capabilities, fit, reset, step, save, "
           "load, inspect, info)");
      break;
    }
    case MIMIC_KIND_CONTROLLER: {
      const auto a = read_api<mimic_controller_api>(api, kControllerApiSize20, where);
      need(a.destroy && a.get_extension && a.capabilities && a.reset && a.step,
           "a required function (destroy, get_extension, capabilities, reset, step)");
      break;
    }
    case MIMIC_KIND_ROBOT: {
      const auto a = read_api<mimic_robot_api>(api, kRobotApiSize20, where);
      need(a.destroy && a.get_extension && a.capabilities && a.info && a.limits && a.reset &&
               a.read_state && a.apply,
           "a required function (destroy, get_extension, capabilities, info, limits, reset, "
           "read_state, apply)");
      break;
    }
    default:
      throw Error(where + ": unknown plugin kind " + std::to_string(p.kind) +
                  " (expected 1 encoder, 2 controller or 3 robot)");
  }
}

}  // namespace

std::vector<std::shared_ptr<const Plugin>> checked_plugins(const mimic_library* f,
                                                           const std::filesystem::path& path,
                                                           std::shared_ptr<void> library) {
  const std::string where = path.string();
  // abi_major, abi_minor and struct_size lead the returned struct in every version (1.x: the
  // descriptor), so they are read first and alone.
  mimic_library head{};
  if (!f) throw Error(where + ": " MIMIC_PLUGIN_ENTRY_SYMBOL "() returned no factory");
  if (!read_foreign(f, &head, offsetof(mimic_library, struct_size) + sizeof head.struct_size))
    throw Error(where + ": " MIMIC_PLUGIN_ENTRY_SYMBOL
                        "() returned a pointer to memory that "
                        "cannot be read");
  if (head.abi_major != MIMIC_ABI_MAJOR)
    throw Error(where + ": plugin built for mimic ABI " +
                version_string(head.abi_major, head.abi_minor) + " but this host speaks ABI " +
                version_string(MIMIC_ABI_MAJOR, MIMIC_ABI_MINOR) +
                " (majors must match; rebuild the plugin against this mimic's headers)");
  if (head.struct_size < kLibrarySize20)
    throw Error(where + ": factory too small (" + std::to_string(head.struct_size) + " bytes)");
  if (!read_foreign(f, &head, kLibrarySize20))
    throw Error(where + ": factory runs into memory that cannot be read");
  if (!head.count || !head.descriptor || !head.create)
    throw Error(where + ": factory lacks count, descriptor or create");
  if (!in_loaded_object(reinterpret_cast<const void*>(head.count)) ||
      !in_loaded_object(reinterpret_cast<const void*>(head.descriptor)) ||
      !in_loaded_object(reinterpret_cast<const void*>(head.create)))
    throw Error(where +
                ": factory's count, descriptor or create points outside every loaded "
                "library");
  const uint32_t n = head.count();
  if (n == 0) throw Error(where + ": the library holds no plugin");
  if (n > kMaxPluginsPerLibrary)
    throw Error(where + ": the library claims " + std::to_string(n) + " plugins (at most " +
                std::to_string(kMaxPluginsPerLibrary) + ")");

  std::vector<std::shared_ptr<const Plugin>> out;
  for (uint32_t i = 0; i < n; ++i) {
    const mimic_plugin* d = head.descriptor(i);
    const std::string at = where + ": plugin " + std::to_string(i + 1) + " of " + std::to_string(n);
    if (!d) throw Error(at + ": no descriptor");
    mimic_plugin copy{};
    if (!read_foreign(d, &copy.struct_size, sizeof copy.struct_size))
      throw Error(at + ": descriptor points to memory that cannot be read");
    if (copy.struct_size < kPluginSize20)
      throw Error(at + ": descriptor too small (" + std::to_string(copy.struct_size) + " bytes)");
    if (!read_foreign(d, &copy, kPluginSize20))
      throw Error(at + ": descriptor runs into memory that cannot be read");
    auto p = std::make_shared<Plugin>();
    p->id = string_field(copy.id, kMaxIdLength, false, at, "id");
    if (!valid_id(p->id))
      throw Error(at + ": plugin id '" + p->id + "' must be a non-empty [a-z0-9_]+ string");
    const std::string named = where + ": plugin '" + p->id + "'";
    p->version = string_field(copy.version, kMaxVersionLength, true, named, "version");
    p->summary = string_field(copy.summary, kMaxSummaryLength, true, named, "summary");
    p->params_toml = string_field(copy.params_toml, kMaxParamsLength, true, named, "params_toml");
    if (!copy.api) throw Error(named + " has no api table");
    p->path = std::filesystem::absolute(path);
    p->library = library;
    p->factory = f;
    p->descriptor = d;
    p->kind = copy.kind;
    p->provides = copy.provides;
    p->needs = copy.needs;
    p->abi_major = head.abi_major;
    p->abi_minor = head.abi_minor;
    check_api(*p, copy.api);
    for (const auto& q : out)
      if (q->kind == p->kind && q->id == p->id)
        throw Error(where + ": holds two " + kind_name(p->kind) + " plugins named '" + p->id + "'");
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace mimic
