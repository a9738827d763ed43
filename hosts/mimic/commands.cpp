#include "commands.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>

#include "core/common/error.hpp"
#include "core/params/param_schema.hpp"
#include "core/runtime/analyze.hpp"
#include "core/runtime/pipeline.hpp"
#include "core/runtime/pipeline_settings.hpp"
#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/runtime/run.hpp"

extern const char* const mimic_default_pipeline;

namespace mimic::host {

namespace fs = std::filesystem;

namespace {

PluginRegistry scan(const PluginArgs& args) {
  for (const auto& d : args.plugin_dirs)
    if (!fs::is_directory(d)) throw Error("--plugin-dir " + d.string() + ": no such folder");
  PluginLoadOptions options;
  options.allow_unsafe_permissions = args.allow_unsafe_plugins;
  options.first_plugin_wins = args.first_plugin_wins;
  options.probe_cache = default_probe_cache();
  return PluginRegistry(plugin_search_path(args.plugin_dirs), options);
}

/// What opening the libraries so far found wrong (the registry opens them as they are needed).
void report(const PluginRegistry& r) {
  for (const auto& w : r.warnings()) spdlog::warn("{}", w);
  for (const auto& c : r.conflicts()) spdlog::warn("{}", c);
  for (const auto& f : r.failures()) spdlog::warn("skipping {}", f.message);
}

}  // namespace

int run(const RunArgs& args) {
  PluginRegistry registry = scan(args.plugin);

  toml::table doc;
  std::string origin;
  fs::path base_dir;
  std::string default_name;
  if (args.pipeline.empty()) {
    origin = "<default pipeline>";
    doc = parse_pipeline_text(mimic_default_pipeline, origin);
    default_name = "default";
    spdlog::info(
        "no pipeline given: running the embedded default pipeline "
        "(configs/pipelines/default.toml)");
  } else {
    origin = args.pipeline;
    doc = read_pipeline_file(args.pipeline);
    base_dir = fs::path(args.pipeline).parent_path();
    default_name = fs::path(args.pipeline).stem().string();
  }
  for (const auto& notice : apply_overrides(doc, args.overrides)) spdlog::info("{}", notice);
  const Pipeline pipeline = resolve_pipeline(doc, origin, base_dir, default_name, registry);
  report(registry);
  for (const auto& w : pipeline.warnings) spdlog::warn("{}", w);

  fs::path out = args.out;
  if (out.empty()) out = pipeline.output.dir;
  if (out.empty()) out = fs::path("runs") / pipeline.name;
  spdlog::info("pipeline '{}': encoder {}, controller {}, robot {}", pipeline.name,
               pipeline.encoder_lib->id, pipeline.controller_lib->id, pipeline.robot_lib->id);
  const RunResult result = run_pipeline(pipeline, out);
  std::printf("wrote %s\n", fs::absolute(result.dir).string().c_str());
  if (result.stopped_attempts > 0) {
    // The run folder is whole; some attempts in it are not (metrics.json says which and why).
    std::string first;
    for (const auto& a : result.attempts)
      if (!a.failure.empty()) {
        first = a.failure;
        break;
      }
    std::fprintf(stderr, "mimic: %d of %zu attempts stopped early (see metrics.json): %s\n",
                 result.stopped_attempts, result.attempts.size(), first.c_str());
    return 3;
  }
  return 0;
}

int analyze(const fs::path& run_dir) {
  const nlohmann::json report = analyze_run(run_dir);
  std::printf("%-6s %-14s %-26s %-26s\n", "STATE", "BASIC", "EXTENDED kP=0 (c / d)",
              "EXTENDED kP=max (c / d)");
  auto verdict = [](bool ok) { return ok ? "stable" : "UNSTABLE"; };
  for (const auto& st : report["states"]) {
    const auto& e = st["extended"];
    std::printf("%-6d %-14s %-8s / %-15s %-8s / %-15s\n", st["state"].get<int>(),
                verdict(st["basic"]["stable"]), verdict(e[0]["continuous"]["stable"]),
                verdict(e[0]["discrete"]["stable"]), verdict(e[1]["continuous"]["stable"]),
                verdict(e[1]["discrete"]["stable"]));
  }
  std::printf("wrote %s\n", fs::absolute(run_dir / "stability.json").string().c_str());
  return 0;
}

int plugins(const PluginArgs& args) {
  PluginRegistry registry = scan(args);
  std::printf("%-11s %-14s %-9s %-5s %s\n", "KIND", "ID", "VERSION", "ABI", "PATH");
  for (const auto& p : registry.plugins())
    std::printf("%-11s %-14s %-9s %u.%-3u %s\n", kind_name(p->kind).c_str(), p->id.c_str(),
                p->version.c_str(), p->abi_major, p->abi_minor, p->path.string().c_str());
  for (const auto& f : registry.failures()) std::printf("broken: %s\n", f.message.c_str());
  for (const auto& w : registry.warnings()) spdlog::warn("{}", w);
  for (const auto& c : registry.conflicts()) spdlog::warn("{}", c);
  std::printf("searched:");
  for (const auto& d : registry.search_path()) std::printf(" %s", d.string().c_str());
  std::printf("\n");
  return 0;
}

int describe(const std::string& id, bool as_schema, const PluginArgs& args) {
  struct HostSection {
    const char* name;
    ParamSchema schema;
  };
  const HostSection host_sections[] = {{"data", data_table().schema()},
                                       {"reproduction", reproduction_table().schema()},
                                       {"perturbation", perturbation_table().schema()},
                                       {"output", output_table().schema()}};
  for (const auto& s : host_sections)
    if (id == s.name) {
      if (as_schema)
        std::printf("%s", s.schema.to_toml().c_str());
      else
        std::printf("[%s] (pipeline section of the host)\n%s", s.name, s.schema.describe().c_str());
      return 0;
    }
  PluginRegistry registry = scan(args);
  bool found = false;
  for (const auto& p : registry.plugins()) {
    if (p->id != id) continue;
    found = true;
    const ParamSchema schema = ParamSchema::parse(p->params_toml, p->describe());
    if (as_schema) {  // the schema document (mimic_plugin.params_toml), as the host reads it
      std::printf("%s", schema.to_toml().c_str());
      continue;
    }
    std::printf(
        "%s '%s' %s (ABI %u.%u)\n  %s\n  %s\n  provides: %s\n  needs: %s\n\n"
        "[%s] parameters (plugin = \"%s\"):\n%s\n",
        kind_name(p->kind).c_str(), p->id.c_str(), p->version.c_str(), p->abi_major, p->abi_minor,
        p->summary.c_str(), p->path.string().c_str(), capability_names(p->provides).c_str(),
        capability_names(p->needs).c_str(), kind_name(p->kind).c_str(), p->id.c_str(),
        schema.describe().c_str());
    // A robot with kinematics: its joints, limits and frames, as its default configuration has
    // them (the sources are cited in the plugin's summary and description files).
    if (p->kind == MIMIC_KIND_ROBOT && (p->provides & MIMIC_CAP_KINEMATICS)) {
      const RobotHandle robot(p, "");
      if (const auto joints = robot_joints(robot))
        std::printf("%s\n", describe_robot_joints(*joints).c_str());
    }
  }
  report(registry);
  if (!found)
    throw Error("no plugin or pipeline section '" + id +
                "' (try `mimic plugins`, or one of: data, reproduction, perturbation, output)");
  return 0;
}

}  // namespace mimic::host
