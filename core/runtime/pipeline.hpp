// Pipelines: a TOML file naming the data, the encoder, controller and robot plugins, the
// reproduction, the perturbation and the outputs. Parsing gives file:line errors; resolution
// checks every key against its schema (host sections against their parameter tables, plugin
// sections against the plugin's params_toml), fills in every default, and gives the host's
// sections as typed settings; the run folder keeps the fully resolved pipeline.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/params/param_schema.hpp"
#include "core/runtime/pipeline_settings.hpp"
#include "core/runtime/plugin_registry.hpp"

namespace mimic {

struct Pipeline {
  std::string name;
  std::string origin;              ///< file path, or "<default pipeline>"
  std::filesystem::path base_dir;  ///< relative data paths are tried here first
  DataSettings data;
  ReproductionSettings reproduction;
  PerturbationSettings perturbation;
  MetricsSettings metrics;
  OutputSettings output;
  /// The plugins' parameters, resolved against their schemas: the plugins' to read (handed
  /// over the ABI as TOML).
  toml::table encoder, controller, robot;
  std::string encoder_plugin, controller_plugin, robot_plugin;  ///< id or path to a .so
  std::string encoder_model;  ///< [encoder] model: a saved model to load instead of fitting
  std::shared_ptr<const Plugin> encoder_lib, controller_lib, robot_lib;
  /// Where each plugin parameter was given ("encoder.kp" -> "file:line:col" or "--set
  /// encoder.kp"), for messages about them once the data are read.
  std::map<std::string, std::string> given;
  /// Things resolution noticed but that do not stop a run (a [data] key the source ignores).
  std::vector<std::string> warnings;

  /// The fully resolved pipeline as a TOML document.
  std::string to_toml() const;

  /// The host's sections as resolved (every default filled), for to_toml().
  toml::table resolved_host;
};

/// Parses pipeline text; a syntax error reads "<origin>:<line>:<col>: <what>".
toml::table parse_pipeline_text(std::string_view text, const std::string& origin);
/// Reads and parses a pipeline file (a missing file is an error naming it).
toml::table read_pipeline_file(const std::filesystem::path& file);

/// Applies "section.key=value" (value parsed as TOML, else taken as a string).
void apply_override(toml::table& doc, std::string_view assignment);

/// Applies every override. One that names another plugin for a section
/// (`--set encoder.plugin=dmp` on an hmm pipeline) swaps it: the old plugin's keys are dropped,
/// unless also given as overrides, and each drop is returned as a notice for the log.
std::vector<std::string> apply_overrides(toml::table& doc,
                                         const std::vector<std::string>& overrides);
/// Validates the document and resolves every section and plugin.
Pipeline resolve_pipeline(const toml::table& doc, const std::string& origin,
                          const std::filesystem::path& base_dir, const std::string& default_name,
                          const PluginRegistry& registry);

/// A data path of the pipeline: tried against base_dir, then as given.
std::filesystem::path resolve_data_path(const Pipeline& p, const std::string& path);

}  // namespace mimic
