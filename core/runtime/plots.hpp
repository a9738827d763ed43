// Plots of a run, with gnuplot: for each figure the data (.dat), the script
// (.gp) that made it, the PNG and the SVG, in <run>/plots/, so a user can restyle it. Every
// figure has a title naming the pipeline and its plugins, a legend, and labelled axes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/runtime/reproduction.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// Is gnuplot on the PATH?
bool gnuplot_available();

/// The first lines of every script the host writes: a PNG (pngcairo) by default, an SVG when the
/// script is run with `gnuplot -e 'vector=1'`, each into <name>.<ext>.tmp.
std::string gnuplot_terminal(const std::string& name, int width, int height,
                             const std::string& font = "");

/// Runs <name>.gp in `dir` twice (gnuplot_terminal: PNG, then SVG); the files it writes are
/// renamed to <name>.png and <name>.svg on success. Returns false (with a warning) when gnuplot
/// fails or is absent.
bool render_gnuplot(const std::filesystem::path& dir, const std::string& name);

/// Text for a gnuplot single-quoted string: quotes doubled, line breaks as spaces.
std::string gnuplot_text(const std::string& s);

/// The encoder's autonomous field f(x) (D = 2), or empty when it offers none.
using FieldFn = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Trajectories (demos, reproductions, 1-σ ellipses of the position marginal
/// of the Gaussians in `inspect_json`), κP(t), log-likelihood L(t) and weights h(t).
/// `title` heads the trajectories plot (the pipeline and its plugins).
/// `held_out` ([data] test, may be empty) are drawn dashed beside the training demonstrations.
void write_run_plots(const std::filesystem::path& run_dir, const DemoSet& demos,
                     const std::vector<Attempt>& attempts, const std::string& inspect_json,
                     const std::string& title = "", const FieldFn& field_velocity = {},
                     const DemoSet& held_out = {});

}  // namespace mimic
