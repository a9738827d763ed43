#include "core/runtime/data_source.hpp"

#include "core/runtime/param_schema.hpp"

#include <algorithm>
#include <vector>

#include "core/common/error.hpp"
#include "core/data/csv_loader.hpp"
#include "core/data/mat_loader.hpp"
#include "core/data/validate.hpp"
#include "core/data/vite.hpp"
#include "core/signal/differentiation.hpp"

namespace mimic {

namespace {

/// [data] demos as a selection for files: "all" -> {}, N -> 1..N, [a, b] -> {a, b}.
std::vector<int> selection(const toml::table& data, const std::string& origin) {
  const toml::node& n = *data.get("demos");
  std::vector<int> out;
  if (n.is_string()) return out;
  if (auto count = n.value_exact<int64_t>()) {
    if (*count > 1000000)
      throw Error(where(n, origin, "data.demos") + ": [data] demos: at most 1000000");
    for (int64_t i = 1; i <= *count; ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  for (const toml::node& e : *n.as_array()) {
    auto v = e.value_exact<int64_t>();
    if (!v || *v < 1 || *v > 1000000)
      throw Error(where(e, origin, "data.demos") +
                  ": [data] demos: expected 1-based demonstration numbers");
    out.push_back(static_cast<int>(*v));
  }
  return out;
}

}  // namespace

DemoSet load_demonstrations(const Pipeline& p) {
  const toml::table& d = p.data;
  const std::string source = *d["source"].value<std::string>();
  const std::string path_text = *d["path"].value<std::string>();
  DemoSet set;
  if (source == "vite") {
    ViteOptions o;
    o.dims = static_cast<int>(*d["dims"].value<int64_t>());
    const toml::node& demos = *d.get("demos");
    if (demos.is_array())
      throw Error(where(demos, p.origin, "data.demos") +
                  ": [data] demos: for source = \"vite\" give a number of demonstrations");
    if (auto n = demos.value_exact<int64_t>()) {
      if (*n > 100000)
        throw Error(where(demos, p.origin, "data.demos") +
                    ": [data] demos: at most 100000 for vite");
      o.demos = static_cast<int>(*n);
    }
    o.keypoints = static_cast<int>(*d["keypoints"].value<int64_t>());
    o.noise = *d["noise"].value<double>();
    o.seed = static_cast<uint64_t>(*d["seed"].value<int64_t>());
    o.dt = *d["dt"].value<double>();
    set = generate_vite(o);
  } else {
    if (path_text.empty())
      throw Error(p.origin + ": [data] path: source = \"" + source + "\" needs a file path");
    const auto path = resolve_data_path(p, path_text);
    if (source == "csv") {
      set = load_csv(path);
      const auto sel = selection(d, p.origin);
      if (!sel.empty()) {
        DemoSet picked;
        picked.source = set.source;
        for (int i : sel) {
          if (i > static_cast<int>(set.size()))
            throw Error(path.string() + ": demo " + std::to_string(i) +
                        " requested but the file has " + std::to_string(set.size()));
          picked.demos.push_back(set.demos[static_cast<std::size_t>(i - 1)]);
        }
        set = std::move(picked);
      }
      if (*d["velocity"].value<std::string>() == "central_differences")
        for (Demonstration& demo : set.demos)
          demo.velocity = central_differences(demo.position, demo.t);
      const auto every = static_cast<Eigen::Index>(*d["subsample"].value<int64_t>());
      if (every > 1)
        for (Demonstration& demo : set.demos) {
          const Eigen::Index n =
              (demo.length() + every - 1) / every;  // keeps samples 0, k, 2k, ...
          Demonstration kept;
          kept.label = demo.label;
          kept.t.resize(n);
          kept.position.resize(demo.dim(), n);
          kept.velocity.resize(demo.dim(), n);
          for (Eigen::Index i = 0; i < n; ++i) {
            kept.t(i) = demo.t(i * every);
            kept.position.col(i) = demo.position.col(i * every);
            kept.velocity.col(i) = demo.velocity.col(i * every);
          }
          demo = std::move(kept);
        }
    } else {
      MatOptions o;
      o.demos = selection(d, p.origin);
      o.subsample = static_cast<int>(*d["subsample"].value<int64_t>());
      o.velocity = *d["velocity"].value<std::string>() == "central_differences"
                       ? MatOptions::Velocity::central_differences
                       : MatOptions::Velocity::automatic;
      set = source == "lasa" ? load_lasa(path, o) : load_letters(path, o);
    }
  }
  validate_demo_set(set, set.source.empty() ? source : set.source);
  return set;
}

double median_sample_interval(const DemoSet& demos) {
  std::vector<double> dts;
  for (const Demonstration& d : demos.demos)
    for (Eigen::Index k = 1; k < d.length(); ++k) dts.push_back(d.t(k) - d.t(k - 1));
  if (dts.empty()) throw Error("no sample intervals in the demonstrations");
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2),
                   dts.end());
  return dts[dts.size() / 2];
}

}  // namespace mimic
