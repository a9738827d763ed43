#include "core/runtime/data_source.hpp"

#include <algorithm>
#include <filesystem>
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
std::vector<int> selection(const DataSettings& d) {
  if (!d.demo_count) return d.demo_list;
  std::vector<int> out;
  for (int i = 1; i <= *d.demo_count; ++i) out.push_back(i);
  return out;
}

/// [data] test as numbers in the file: the list, or the N after the last training one.
std::vector<int> test_selection(const DataSettings& d, const std::vector<int>& train) {
  if (!d.test_count) {
    for (int i : d.test_list)
      if (std::find(train.begin(), train.end(), i) != train.end())
        throw Error(d.test_where + ": demonstration " + std::to_string(i) +
                    " is also a training one ([data] demos or train): held-out "
                    "demonstrations are never learned from");
    return d.test_list;
  }
  if (train.empty())
    throw Error(d.test_where +
                ": N held-out demonstrations are those after the training ones, "
                "but demos = \"all\" trains on every one; give demos (or train) as a count or "
                "a list, or test as a list of numbers");
  const int last = *std::max_element(train.begin(), train.end());
  std::vector<int> out;
  for (int i = 1; i <= *d.test_count; ++i) out.push_back(last + i);
  return out;
}

/// Splits the loaded demonstrations into the training and the held-out ones: `set` holds
/// `train` then `test` in that order, or the whole file (train empty: "all") in the file's
/// order, of which the numbers in `test` are held out.
DemoSplit split_loaded(DemoSet set, const std::vector<int>& train, const std::vector<int>& test) {
  DemoSplit out;
  out.train.source = out.test.source = set.source;
  out.test_numbers = test;
  if (!train.empty() || test.empty()) {
    const std::size_t n = train.empty() ? set.size() : train.size();
    for (std::size_t i = 0; i < set.size(); ++i)
      (i < n ? out.train : out.test).demos.push_back(std::move(set.demos[i]));
    out.train_numbers = train;
    for (std::size_t i = out.train_numbers.size(); i < out.train.size(); ++i)
      out.train_numbers.push_back(static_cast<int>(i + 1));  // "all": 1..N
    return out;
  }
  for (int i : test)
    if (i > static_cast<int>(set.size()))
      throw Error(set.source + ": held-out demonstration " + std::to_string(i) +
                  " requested but the file has " + std::to_string(set.size()));
  for (int i : test) out.test.demos.push_back(set.demos[static_cast<std::size_t>(i - 1)]);
  for (std::size_t i = 0; i < set.size(); ++i)
    if (std::find(test.begin(), test.end(), static_cast<int>(i + 1)) == test.end()) {
      out.train.demos.push_back(std::move(set.demos[i]));
      out.train_numbers.push_back(static_cast<int>(i + 1));
    }
  return out;
}

}  // namespace

DemoSplit load_demonstration_split(const Pipeline& p, std::vector<std::string>* columns) {
  if (columns) columns->clear();
  const DataSettings& d = p.data;
  DemoSet set;
  std::vector<int> train, test;  // files: the numbers of both (train empty: all but test)
  if (d.source == DataSettings::Source::vite) {
    ViteOptions o;
    o.dims = d.dims;
    if (!d.demo_list.empty())
      throw Error(d.demos_where + ": for source = \"vite\" give a number of demonstrations");
    if (d.demo_count) {
      if (*d.demo_count > 100000) throw Error(d.demos_where + ": at most 100000 for vite");
      o.demos = *d.demo_count;
    }
    if (!d.test_list.empty())
      throw Error(d.test_where +
                  ": for source = \"vite\" give a number of held-out "
                  "demonstrations (generated after the training ones, with the same seed)");
    for (int i = 1; i <= o.demos; ++i) train.push_back(i);
    if (d.test_count)
      for (int i = 1; i <= *d.test_count; ++i) test.push_back(o.demos + i);
    o.demos += d.test_count.value_or(0);  // the first demos are the same whatever the count
    o.keypoints = d.keypoints;
    o.noise = d.noise;
    o.seed = d.seed;
    o.dt = d.dt;
    set = generate_vite(o);
    if (!d.lower.empty()) {  // the unit box onto [lower, upper]
      const Eigen::Map<const Eigen::VectorXd> lower(d.lower.data(), o.dims);
      const Eigen::VectorXd scale =
          Eigen::Map<const Eigen::VectorXd>(d.upper.data(), o.dims) - lower;
      for (auto& demo : set.demos) {
        demo.position = (scale.asDiagonal() * demo.position).colwise() + lower;
        demo.velocity = scale.asDiagonal() * demo.velocity;
      }
    }
  } else {
    if (d.path.empty())
      throw Error(p.origin + ": [data] path: source = \"" + d.source_name + "\" needs a file path");
    const auto path = resolve_data_path(p, d.path);
    if (std::error_code ec; !std::filesystem::exists(path, ec))
      throw Error(path.string() + ": no such file ([data] path of " + p.origin +
                      (path.is_absolute() ? std::string()
                                          : ", relative to the pipeline's folder or the working "
                                            "directory") +
                      ")",
                  ErrorKind::io);
    train = selection(d);
    test = test_selection(d, train);
    std::vector<int> wanted = train;  // train then test; empty: all
    if (!train.empty()) wanted.insert(wanted.end(), test.begin(), test.end());
    if (d.source == DataSettings::Source::csv) {
      if (d.space == DataSettings::Space::plain) {
        set = load_csv(path);
      } else {  // named columns: joints, or a frame's x, y, z (qw, qx, qy, qz)
        NamedDemoSet named = load_named_csv(path);
        set = std::move(named.set);
        if (columns) *columns = std::move(named.columns);
      }
      if (!wanted.empty()) {
        DemoSet picked;
        picked.source = set.source;
        for (int i : wanted) {
          if (i > static_cast<int>(set.size()))
            throw Error(path.string() + ": demo " + std::to_string(i) +
                        " requested but the file has " + std::to_string(set.size()) +
                        (std::find(test.begin(), test.end(), i) != test.end()
                             ? " (" + d.test_where + ")"
                             : std::string()));
          picked.demos.push_back(set.demos[static_cast<std::size_t>(i - 1)]);
        }
        set = std::move(picked);
      }
      if (d.central_differences)
        for (Demonstration& demo : set.demos)
          demo.velocity = central_differences(demo.position, demo.t);
      const auto every = static_cast<Eigen::Index>(d.subsample);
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
      o.demos = wanted;
      o.subsample = d.subsample;
      o.velocity = d.central_differences ? MatOptions::Velocity::central_differences
                                         : MatOptions::Velocity::automatic;
      try {
        set = d.source == DataSettings::Source::lasa ? load_lasa(path, o) : load_letters(path, o);
      } catch (const Error& e) {
        if (test.empty()) throw;
        std::string held;
        for (int i : test) held += (held.empty() ? "" : ", ") + std::to_string(i);
        throw Error(std::string(e.what()) + " (" + d.test_where + " asks for [" + held + "])",
                    e.kind());
      }
    }
  }
  if (set.source.empty()) set.source = d.source_name;
  validate_demo_set(set, set.source);
  DemoSplit split = split_loaded(std::move(set), train, test);
  if (split.train.empty())
    throw Error(d.test_where + ": every demonstration of " + split.train.source +
                " is held out: none is left to learn from");
  return split;
}

DemoSet load_demonstrations(const Pipeline& p, std::vector<std::string>* columns) {
  return load_demonstration_split(p, columns).train;
}

double median_sample_interval(const DemoSet& demos) {
  const double dt = demos.median_sample_interval();
  if (!(dt > 0)) throw Error("no sample intervals in the demonstrations");
  return dt;
}

}  // namespace mimic
