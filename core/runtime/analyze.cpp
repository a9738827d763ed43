#include "core/runtime/analyze.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/runtime/pipeline.hpp"
#include "core/runtime/plots.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in)
    throw Error(p.string() + ": cannot open (is this a run folder written by `mimic run`?)",
                ErrorKind::io);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& p) {
  auto j = nlohmann::json::parse(read_text(p), nullptr, false);
  if (j.is_discarded()) throw Error(p.string() + ": not valid JSON", ErrorKind::io);
  return j;
}

}  // namespace

StabilitySettings stability_settings(const toml::table& doc, double dt,
                                     const std::string& controller_id) {
  StabilitySettings s;
  s.dt = dt;
  s.kv = 1.0 / dt;
  s.kp_max = 0.0;
  const toml::table* c = doc["controller"].as_table();
  if (c && controller_id == "adaptive_pd") {
    const bool fixed = (*c)["gain"].value_or(std::string("adaptive")) == "fixed";
    s.kp_max = fixed ? (*c)["kp"].value_or(0.0) : (*c)["kp_max"].value_or(2000.0);
    if (auto kv = (*c)["kv"].value<double>()) s.kv = *kv;
    // adaptive_pd caps its adaptive κP at the deadbeat gain (2 - κV Δt)/Δt² (the plugin's
    // euler_stability.hpp): analyse the stiffness the controller can actually reach.
    if (!fixed) s.kp_max = std::min(s.kp_max, (2.0 - s.kv * dt) / (dt * dt));
  }
  if (const toml::table* e = doc["encoder"].as_table())
    s.target_position = (*e)["target_position"].value_or(std::string("gmr_on_desired_velocity"));
  return s;
}

void write_stability(const fs::path& run_dir, const nlohmann::json& report, bool plots) {
  write_file_atomically(run_dir / "stability.json", report.dump(2) + "\n");
  if (!plots || report["states"].empty()) return;
  const fs::path dir = run_dir / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  write_file_atomically(dir / "poles.dat", [&](std::ostream& out) {
    out << "# index 0: basic poles (Eq. 2); index 1: extended, kP = 0; index 2: extended, kP = "
           "kP_max"
           " (continuous time). Columns: re im state\n";
    for (int block = 0; block < 3; ++block) {
      for (const auto& st : report["states"]) {
        const auto& poles =
            block == 0 ? st["basic"]["poles"]
                       : st["extended"][static_cast<std::size_t>(block - 1)]["continuous"]["poles"];
        for (const auto& p : poles)
          out << p[0].get<double>() << ' ' << p[1].get<double>() << ' ' << st["state"] << '\n';
      }
      out << "\n\n";
    }
  });
  std::ostringstream gp;
  gp << "# Poles of each state's linear system (Figs. 1-2): left the basic model, right the "
        "extended one.\n"
     << "set terminal pngcairo size 1100,500 noenhanced\nset output 'poles.png.tmp'\n"
     << "set multiplot layout 1,2\nset grid\nset xzeroaxis lt -1\nset yzeroaxis lt -1\n"
     << "set xlabel 'Re'\nset ylabel 'Im'\nset title 'basic model: eig(A_i)'\n"
     << "plot 'poles.dat' index 0 using 1:2:3 with points pt 7 ps 1.5 lc variable notitle\n"
     << "set title 'extended: kP = 0 (o), kP = kP_max (x)'\n"
     << "plot 'poles.dat' index 1 using 1:2:3 with points pt 6 ps 1.5 lc variable notitle, \\\n"
     << "     '' index 2 using 1:2:3 with points pt 2 ps 1.5 lc variable notitle\n"
     << "unset multiplot\n";
  write_file_atomically(dir / "poles.gp", gp.str());
  if (gnuplot_available()) render_gnuplot(dir, "poles");
}

nlohmann::json analyze_run(const fs::path& run_dir) {
  const toml::table doc = read_pipeline_file(run_dir / "pipeline.toml");
  const nlohmann::json metrics = read_json(run_dir / "metrics.json");
  const nlohmann::json inspect = read_json(run_dir / "inspect.json");
  if (!inspect.value("state_space", false))
    throw Error((run_dir / "inspect.json").string() +
                ": this encoder's Gaussians are not a dynamical system ẋ = f(x) (no "
                "\"state_space\": true), so there are no poles to analyse");
  if (!metrics.contains("dt")) throw Error((run_dir / "metrics.json").string() + ": no \"dt\"");
  if (!metrics.contains("controller") || !metrics["controller"].is_string())
    throw Error((run_dir / "metrics.json").string() + ": no \"controller\"");
  const StabilitySettings s = stability_settings(doc, metrics["dt"].get<double>(),
                                                 metrics["controller"].get<std::string>());
  nlohmann::json report = stability_report(inspect, s);
  const bool plots = doc["output"]["plots"].value_or(true);
  write_stability(run_dir, report, plots);
  return report;
}

}  // namespace mimic
