#include "core/runtime/analyze.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/runtime/pipeline.hpp"
#include "core/runtime/plots.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec))
    throw Error(p.string() + ": cannot open (is this a run folder written by `mimic run`?)",
                ErrorKind::io);
  return read_input_file(p, kMaxModelBytes, "run folder's file");
}

nlohmann::json read_json(const fs::path& p) {
  auto j = nlohmann::json::parse(read_text(p), nullptr, false);
  if (j.is_discarded()) throw Error(p.string() + ": not valid JSON", ErrorKind::io);
  return j;
}

}  // namespace

void write_stability(const fs::path& run_dir, const nlohmann::json& report, bool plots,
                     const std::string& title) {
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
        "extended one; a colour per state.\n"
     << gnuplot_terminal("poles", 1300, 620)
     << "set multiplot layout 1,2 margins 0.07,0.98,0.2,0.88 spacing 0.08 title '"
     << gnuplot_text((title.empty() ? std::string() : title + ": ") +
                     "poles of each state (1/s, continuous time)")
     << "'\nset grid\nset xzeroaxis lt -1\nset yzeroaxis lt -1\n"
     << "set key outside bottom center horizontal\n"
     << "set xlabel 'Re (1/s)'\nset ylabel 'Im (1/s)'\nset title 'basic model: eig(A_i), Eq. 2'\n";
  // A clause per state, its colour the state's (linetype i), so the colours are keyed.
  std::vector<int> states;
  for (const auto& st : report["states"]) states.push_back(st["state"].get<int>());
  const auto clauses = [&](int index, int point, bool titled) {
    std::string c;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const std::string s = std::to_string(states[k]);
      c += (k ? ", \\\n     " : "") + std::string("'poles.dat' index ") + std::to_string(index) +
           " using 1:($3 == " + s + " ? $2 : NaN) with points pt " + std::to_string(point) +
           " ps 1.5 lc " + std::to_string(k + 1) +
           (titled ? " title 'state " + s + "'" : std::string(" notitle"));
    }
    return c;
  };
  gp << "plot " << clauses(0, 7, true) << "\n"
     << "set title 'extended model, Appendix A'\n"
     << "plot " << clauses(1, 6, false) << ", \\\n     " << clauses(2, 2, false)
     << ", \\\n     NaN with points pt 6 ps 1.5 lc rgb 'black' title 'kP = 0', \\\n"
     << "     NaN with points pt 2 ps 1.5 lc rgb 'black' title 'kP = kP_max'\n"
     << "unset multiplot\n";
  write_file_atomically(dir / "poles.gp", gp.str());
  if (gnuplot_available()) render_gnuplot(dir, "poles");
}

nlohmann::json analyze_run(const fs::path& run_dir) {
  const fs::path file = run_dir / "state_space.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    (void)read_json(run_dir / "metrics.json");  // a clear error when this is no run folder
    throw Error(file.string() +
                ": absent: this run's encoder offers no " MIMIC_EXT_ENCODER_STATE_SPACE
                ", so there are no linear systems to analyse");
  }
  std::vector<LinearState> states;
  StabilitySettings settings;
  try {
    std::tie(states, settings) = state_space_from_json(read_json(file), file.string());
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": malformed: " + e.what(), ErrorKind::io);
  }
  const nlohmann::json report = stability_report(states, settings);
  const toml::table doc = read_pipeline_file(run_dir / "pipeline.toml");
  const nlohmann::json metrics = read_json(run_dir / "metrics.json");
  const std::string title = metrics.value("pipeline", std::string("run")) + ": " +
                            metrics.value("encoder", std::string("?")) + " + " +
                            metrics.value("controller", std::string("?"));
  write_stability(run_dir, report, doc["output"]["plots"].value_or(true), title);
  return report;
}

}  // namespace mimic
