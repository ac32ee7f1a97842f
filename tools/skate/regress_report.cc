// The report of `skate regress` (regress_report.h). Over 500 lines by choice: Table I, its
// checks and the gnuplot scripts of every figure are one report, read together.
#include "regress_report.h"

#include "regress_index.h"

#include <algorithm>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "skate/evaluation/log_schema.h"

extern char** environ;

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

// One CSV line into fields; double quotes protect commas.
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

// A CSV file's data rows with their line numbers (the header and `#` comments skipped).
struct CsvRow {
  int line{0};
  std::vector<std::string> fields;
};

std::vector<CsvRow> ReadCsv(const std::string& path, size_t min_fields) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<CsvRow> rows;
  std::string line;
  std::getline(in, line);  // header
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    rows.push_back({number, SplitCsv(line)});
    if (rows.back().fields.size() < min_fields) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected " +
                               std::to_string(min_fields) + " fields");
    }
  }
  return rows;
}

// Field `index` of a row as a number; empty is NaN when `empty_ok` (a gait the paper did not
// measure).
double CsvNumber(const std::string& path, const CsvRow& row, size_t index, const char* what,
                 bool empty_ok) {
  const std::string& text = row.fields[index];
  if (text.empty() && empty_ok) return std::nan("");
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(path + ":" + std::to_string(row.line) + ": field " +
                           std::to_string(index + 1) + " (" + what + "): expected a number" +
                           (empty_ok ? " or nothing" : "") + ", got '" + text + "'");
}

struct Stat {
  double mean{std::nan("")}, std{std::nan("")};
  int n{0};
};

Stat Of(const std::vector<double>& x) {
  Stat s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / (s.n - 1));  // sample standard deviation, as for the paper's trials
  return s;
}

std::string Pm(const Stat& s, const char* fmt) {
  if (std::isnan(s.mean)) return "n/a";
  char a[32], b[32];
  std::snprintf(a, sizeof(a), fmt, s.mean);
  if (std::isnan(s.std)) return a;
  std::snprintf(b, sizeof(b), fmt, s.std);
  return std::string(a) + " ± " + b;
}

std::string Pm(double mean, double std, const char* fmt) {
  Stat s;
  s.mean = mean;
  s.std = std;
  return Pm(s, fmt);
}

bool IsPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0 && fs::file_size(path) > 1000;
}

int RunGnuplot(const std::string& script, const std::string& log) {
  std::vector<std::string> args = {"gnuplot", script};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Writes `script` beside the PNG it draws (NAME.gp for NAME.png), removes a stale PNG and runs
// gnuplot, its output appended to `log`.
void DrawPlot(const std::string& png, const std::string& script, const std::string& log) {
  const std::string path = fs::path(png).replace_extension(".gp").string();
  std::ofstream(path) << script;
  fs::remove(png);
  RunGnuplot(path, log);
}

// Leg names from derived.csv's header (its <leg>_phase columns, in order).
std::vector<std::string> LegsOf(const std::string& derived) {
  std::ifstream in(derived);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> legs;
  const std::string suffix = "_" + std::string(evaluation::logs::derived::kPhase.name);
  for (const std::string& c : SplitCsv(header)) {
    if (c.size() > suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0)
      legs.push_back(c.substr(0, c.size() - suffix.size()));
  }
  return legs;
}

// x with `digits` decimals, or "n/a" when it was not measured (NaN).
std::string Fixed(double x, int digits) {
  if (std::isnan(x)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

// gnuplot's 1-based column of a derived.csv field (`leg` for a per-leg one).
int Col(const evaluation::logs::Field& field, const std::vector<std::string>& legs,
        const std::string& leg = "") {
  return evaluation::logs::ColumnNumber(evaluation::logs::derived::kLog, field, leg, {}, legs);
}

namespace d = evaluation::logs::derived;

const char* kTerminal = "set terminal pngcairo size 1200,900 font 'Sans,10'\n";

// Fig. 5 of the paper for one gait: torso lateral position and height, desired vs measured,
// with the gait diagram (push and swing of every leg) beneath.
std::string Fig5Script(const std::string& gait, const std::string& derived, const std::string& png,
                       double t0, double t1) {
  const std::vector<std::string> legs = LegsOf(derived);
  std::ostringstream s;
  s << kTerminal << "set output '" << png << "'\n"
    << "set datafile separator ','\nset key outside right top\nset grid\n"
    << "set xrange [" << t0 << ":" << t1 << "]\n"
    << "set multiplot layout 3,1 title '" << gait
    << ": torso lateral position and height, desired vs measured (cf. Fig. 5)'\n"
    << "set ylabel 'lateral [m]'\n"
    << "plot '" << derived << "' every ::1 using 1:" << Col(d::kPlanLateral, legs)
    << " with lines lw 2 title 'desired (plan)', '" << derived
    << "' every ::1 using 1:" << Col(d::kEstimatedLateral, legs)
    << " with lines title 'estimated', '" << derived
    << "' every ::1 using 1:" << Col(d::kLateral, legs) << " with lines title 'measured (truth)', '"
    << derived << "' every ::1 using 1:" << Col(d::kComLateral, legs)
    << " with lines dt 2 title 'COM (truth)'\n"
    << "set ylabel 'height [m]'\n"
    << "plot '" << derived << "' every ::1 using 1:" << Col(d::kPlanHeight, legs)
    << " with lines lw 2 title 'desired (plan)', '" << derived
    << "' every ::1 using 1:" << Col(d::kEstimatedHeight, legs)
    << " with lines title 'estimated', '" << derived
    << "' every ::1 using 1:" << Col(d::kHeight, legs) << " with lines title 'measured (truth)'\n"
    << "set ylabel 'leg'\nset xlabel 'time [s]'\nset yrange [-0.5:" << legs.size() - 0.5 << "]\n"
    << "set ytics (";
  for (size_t i = 0; i < legs.size(); ++i) s << (i ? ", " : "") << "'" << legs[i] << "' " << i;
  s << ")\nplot ";
  for (size_t i = 0; i < legs.size(); ++i) {
    const int c = Col(d::kPhase, legs, legs[i]);
    s << (i ? ", " : "") << "'" << derived << "' every ::1 using 1:(column(" << c << ")==1 ? " << i
      << " : 1/0) with points pt 5 ps 0.6 lc rgb '#d62728' " << (i ? "notitle" : "title 'push'")
      << ", '" << derived << "' every ::1 using 1:(column(" << c << ")==2 ? " << i
      << " : 1/0) with points pt 5 ps 0.6 lc rgb '#1f77b4' " << (i ? "notitle" : "title 'swing'");
  }
  s << "\nunset multiplot\n";
  return s.str();
}

// Every leg's contact point along the heading relative to the torso, push and swing marked.
std::string LegsScript(const std::string& gait, const std::string& derived, const std::string& png,
                       double t0, double t1) {
  const std::vector<std::string> legs = LegsOf(derived);
  std::ostringstream s;
  s << kTerminal << "set output '" << png << "'\n"
    << "set datafile separator ','\nset key outside right top\nset grid\n"
    << "set xrange [" << t0 << ":" << t1 << "]\n"
    << "set title '" << gait
    << ": leg x positions relative to the torso (heading frame); push and swing marked'\n"
    << "set xlabel 'time [s]'\nset ylabel 'x [m]'\nplot ";
  for (size_t i = 0; i < legs.size(); ++i) {
    const int c = Col(d::kPhase, legs, legs[i]);  // the leg's foot_x follows its phase
    s << (i ? ", " : "") << "'" << derived << "' every ::1 using 1:" << c + 1 << " with lines lc "
      << i + 1 << " title '" << legs[i] << "', '" << derived << "' every ::1 using 1:(column(" << c
      << ")==1 ? column(" << c + 1 << ") : 1/0) with points pt 7 ps 0.5 lc rgb '#d62728' "
      << (i ? "notitle" : "title 'push'") << ", '" << derived << "' every ::1 using 1:(column(" << c
      << ")==2 ? column(" << c + 1 << ") : 1/0) with points pt 7 ps 0.3 lc rgb '#1f77b4' "
      << (i ? "notitle" : "title 'swing'");
  }
  s << "\n";
  return s.str();
}

}  // namespace

const RegressGait* RegressReference::GaitOfScenario(const std::string& scenario) const {
  for (const RegressGait& g : gaits) {
    if (g.scenario == scenario) return &g;
  }
  return nullptr;
}

RegressReference LoadRegressReference(const std::string& dir) {
  RegressReference r;
  const std::string table = dir + "/paper_table1.csv";
  static const char* const kPaperFields[6] = {"power_mean",   "power_std", "velocity_mean",
                                              "velocity_std", "cot_mean",  "cot_std"};
  for (const CsvRow& row : ReadCsv(table, 9)) {
    RegressGait g;
    g.gait = row.fields[0];
    g.scenario = row.fields[1];
    if (g.gait.empty() || g.gait.find('_') != std::string::npos) {
      // The bands name gaits as cot_<gait> and ratio_<gait>_<gait>.
      throw std::runtime_error(table + ":" + std::to_string(row.line) +
                               ": expected a gait name without '_', got '" + g.gait + "'");
    }
    for (int i = 0; i < 6; ++i) g.paper[i] = CsvNumber(table, row, 2 + i, kPaperFields[i], true);
    g.source = row.fields[8];
    r.gaits.push_back(g);
  }
  const std::string bands = dir + "/cot_bands.csv";
  for (const CsvRow& row : ReadCsv(bands, 4)) {
    r.bands.push_back({row.fields[0], row.fields[3], CsvNumber(bands, row, 1, "min", false),
                       CsvNumber(bands, row, 2, "max", false)});
  }
  return r;
}

std::string DescribeConditions(const RegressRun& r) {
  std::string out;
  char text[128];
  if (r.friction_scale != 1.0) {
    std::snprintf(text, sizeof text, "friction x%.2f", r.friction_scale);
    out += text;
  }
  if (r.link_mass_scale != 1.0) {
    std::snprintf(text, sizeof text, "%slink masses x%.2f", out.empty() ? "" : ", ",
                  r.link_mass_scale);
    out += text;
  }
  if (r.payload_mass > 0.0) {
    std::snprintf(text, sizeof text, "%spayload %.1f kg at (%.2f, %.2f, %.2f) m",
                  out.empty() ? "" : ", ", r.payload_mass, r.payload_p_B[0], r.payload_p_B[1],
                  r.payload_p_B[2]);
    out += text;
  }
  return out;
}

std::vector<std::string> WriteRegressReport(const RegressOptions& o,
                                            const RegressReference& reference,
                                            const std::vector<RegressRun>& runs, double wall) {
  std::vector<std::string> problems;
  const std::string& dir = o.report;
  fs::create_directories(dir + "/plots");

  // Every run.
  {
    std::ofstream csv(dir + "/runs.csv");
    csv << "scenario,gait,trial,seed,friction_scale,initial_yaw_deg,link_mass_scale,payload_kg,"
           "pass,exit_code,mean_positive_power,average_speed,cot,cot_estimated,fell,wall_s,report,"
           "failed\n";
    for (const RegressRun& r : runs) {
      auto value = [&](const char* k) {
        const auto it = r.values.find(k);
        return it == r.values.end() ? std::nan("") : it->second;
      };
      csv << r.scenario << "," << r.gait << "," << r.trial << "," << r.seed << ","
          << r.friction_scale << "," << r.initial_yaw_deg << "," << r.link_mass_scale << ","
          << r.payload_mass << "," << (r.pass ? 1 : 0) << "," << r.exit_code << ","
          << value("mean_positive_power") << "," << value("average_speed") << "," << value("cot")
          << "," << value("cot_estimated") << "," << value("fell") << "," << r.wall << ","
          << r.report << ",\"" << r.failed << "\"\n";
    }
  }

  // Table I.
  struct Row {
    const RegressGait* gait;
    Stat power, speed, cot;
    int fell{0}, missing{0}, passed{0}, trials{0};
  };
  std::vector<Row> table;
  for (const RegressGait& g : reference.gaits) {
    Row row{&g, {}, {}, {}};
    std::vector<double> p, v, c;
    for (const RegressRun& r : runs) {
      if (r.scenario != g.scenario) continue;
      ++row.trials;
      if (!r.have_summary) {
        ++row.missing;
        continue;
      }
      if (r.pass) ++row.passed;
      if (r.values.count("fell") && r.values.at("fell") > 0.5) ++row.fell;
      p.push_back(r.values.count("mean_positive_power") ? r.values.at("mean_positive_power") : 0);
      v.push_back(r.values.count("average_speed") ? r.values.at("average_speed") : 0);
      c.push_back(r.values.count("cot") ? r.values.at("cot") : 0);
    }
    row.power = Of(p);
    row.speed = Of(v);
    row.cot = Of(c);
    table.push_back(row);
  }
  auto cot_of = [&](const std::string& gait) {
    for (const Row& r : table) {
      if (r.gait->gait == gait) return r.cot.mean;
    }
    return std::nan("");
  };

  const std::string variation =
      "Trial k uses seed (scenario seed + k - 1): the simulator's sensor noise and biases (IMU, "
      "AHRS, encoders, torques) differ per trial" +
      std::string(o.vary_conditions
                      ? "; trials 2..5 also scale every contact's friction by 0.90, 1.10, 0.95, "
                        "1.05, start the robot turned by +2°, -1°, -2°, +1° about the vertical, "
                        "and give the simulated robot what the controller's model does not know: "
                        "link masses x1.05 (trial 2), x0.95 (trial 4) and x0.97 (trial 5), a "
                        "2.5 kg payload on the torso at (0.05, -0.03, 0.08) m (trial 3) (trial 1 "
                        "is the scenario as written)"
                      : "") +
      ".";

  {
    std::ofstream csv(dir + "/table1.csv");
    csv << "gait,scenario,trials,power_mean_W,power_std_W,velocity_mean_mps,velocity_std_mps,"
           "cot_mean,cot_std,paper_power_mean_W,paper_power_std_W,paper_velocity_mean_mps,"
           "paper_velocity_std_mps,paper_cot_mean,paper_cot_std\n";
    for (const Row& r : table) {
      csv << r.gait->gait << "," << r.gait->scenario << "," << r.power.n << "," << r.power.mean
          << "," << r.power.std << "," << r.speed.mean << "," << r.speed.std << "," << r.cot.mean
          << "," << r.cot.std;
      // A gait the paper did not measure (ice) leaves its paper cells empty.
      for (double x : r.gait->paper) {
        csv << ",";
        if (!std::isnan(x)) csv << x;
      }
      csv << "\n";
    }
  }

  // Checks: every cell filled with a spread, nothing fell, the bands and ratios.
  std::vector<std::string> check_lines;
  auto check = [&](bool ok, const std::string& what) {
    check_lines.push_back(std::string(ok ? "pass " : "FAIL ") + what);
    if (!ok) problems.push_back(what);
  };
  // Every trial of every scenario is judged by its scenario's criteria.
  for (const RegressRun& run : runs) {
    char conditions[320];
    const std::string varied = DescribeConditions(run);
    std::snprintf(conditions, sizeof conditions, "trial %d (seed %lld, yaw %+.0f deg%s%s)",
                  run.trial, run.seed, run.initial_yaw_deg, varied.empty() ? "" : ", ",
                  varied.c_str());
    check(run.have_summary && run.pass, run.scenario + " " + conditions + ": " +
                                            (!run.have_summary ? "no summary (" + run.failed + ")"
                                             : run.pass ? std::string("every criterion holds")
                                                        : "failed: " + run.failed));
  }
  for (const Row& r : table) {
    const std::string g = r.gait->gait;
    check(r.trials >= 2 && r.missing == 0, g + ": " + std::to_string(r.trials - r.missing) +
                                               " of " + std::to_string(r.trials) +
                                               " trials reported (need >= 2, none missing)");
    check(r.fell == 0, g + ": no trial fell (" + std::to_string(r.fell) + " fell)");
    for (const auto& [name, s] :
         {std::pair<const char*, Stat>{"power", r.power}, {"velocity", r.speed}, {"COT", r.cot}}) {
      check(!std::isnan(s.mean) && !std::isnan(s.std) && s.std > 0.0,
            g + " " + name + ": mean and std filled, std > 0");
    }
  }
  for (const RegressBand& b : reference.bands) {
    double value = std::nan("");
    std::string what = b.check;
    if (b.check.rfind("cot_", 0) == 0) {
      value = cot_of(b.check.substr(4));
    } else if (b.check.rfind("ratio_", 0) == 0) {
      const std::string rest = b.check.substr(6);
      const size_t us = rest.find('_');
      if (us != std::string::npos) value = cot_of(rest.substr(0, us)) / cot_of(rest.substr(us + 1));
    }
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%s = %.3f in [%g, %g]", b.check.c_str(), value, b.min, b.max);
    const bool holds = !std::isnan(value) && value >= b.min && value <= b.max;
    // A known gap (an open issue) must still fail: the day it holds, the flag has to go.
    if (std::find(o.known_gaps.begin(), o.known_gaps.end(), b.check) != o.known_gaps.end()) {
      check_lines.push_back(std::string(holds ? "FAIL known gap now holds (remove --known-gap): "
                                              : "KNOWN GAP (open, not asserted) ") +
                            buf);
      if (holds) problems.push_back(std::string("known gap now holds: ") + buf);
      continue;
    }
    check(holds, buf);
  }

  // Figures: Fig. 5 and the leg positions per gait (trial 1), the top-view path of all trials.
  std::vector<std::string> plots;
  const std::string log = dir + "/plots/gnuplot.log";
  fs::remove(log);
  for (const Row& r : table) {
    const RegressRun* first = nullptr;
    for (const RegressRun& run : runs) {
      if (run.scenario == r.gait->scenario && (!first || run.trial < first->trial)) first = &run;
    }
    const std::string g = r.gait->gait;
    if (!first || !fs::exists(first->report + "/derived.csv")) {
      check(false, g + ": derived.csv of trial 1 for the plots");
      continue;
    }
    const std::string derived = fs::absolute(first->report + "/derived.csv").string();
    const double t0 = 2.0, t1 = g == "static" ? 14.0 : 8.0;
    for (const bool fig5 : {true, false}) {
      const std::string name = (fig5 ? "fig5_" : "legs_x_") + g;
      const std::string png = fs::absolute(dir + "/plots/" + name + ".png").string();
      DrawPlot(png,
               fig5 ? Fig5Script(g, derived, png, t0, t1) : LegsScript(g, derived, png, t0, t1),
               log);
      plots.push_back(png);
    }
  }
  // Fig. 6: heading desired vs measured in every turning scenario.
  for (const RegressRun& run : runs) {
    if (run.scenario.find("turn") == std::string::npos || run.trial != 1) continue;
    const std::string derived = fs::absolute(run.report + "/derived.csv").string();
    if (!fs::exists(derived)) {
      check(false, run.scenario + ": derived.csv for the yaw plot");
      continue;
    }
    const int yaw_col = Col(d::kYawPlan, LegsOf(derived));
    const std::string name = "fig6_yaw_" + run.scenario;
    const std::string png = fs::absolute(dir + "/plots/" + name + ".png").string();
    std::ostringstream s;
    s << kTerminal << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key top left\nset grid\n"
      << "set title '" << run.scenario
      << ": heading change, desired (plan) and measured (truth)' noenhanced\n"
      << "set xlabel 'time [s]'\nset ylabel 'heading change [rad]'\n"
      << "plot '" << derived << "' every ::1 using 1:" << yaw_col
      << " with lines lw 2 title 'desired', '" << derived << "' every ::1 using 1:" << yaw_col + 1
      << " with lines title 'measured'\n";
    DrawPlot(png, s.str(), log);
    plots.push_back(png);
  }
  // The top view of every turning scenario's torso path with its fitted turning radius (a
  // stepping turn: its path to 90 deg), and the speed over time of every stopping scenario
  // (trial 1 each).
  for (const RegressRun& run : runs) {
    const bool turn = run.scenario.find("turn") != std::string::npos;
    const bool stop = run.scenario.find("stop") != std::string::npos;
    if ((!turn && !stop) || run.trial != 1) continue;
    const std::string derived = fs::absolute(run.report + "/derived.csv").string();
    const std::string truth = fs::absolute(run.report + "/ground_truth.csv").string();
    const std::string planned = fs::absolute(run.report + "/plan.csv").string();
    if (!fs::exists(derived) || !fs::exists(truth) || !fs::exists(planned)) {
      check(false, run.scenario + ": derived.csv, ground_truth.csv and plan.csv for its figure");
      continue;
    }
    auto value = [&](const char* key) {
      const auto it = run.values.find(key);
      return it == run.values.end() ? std::nan("") : it->second;
    };
    const std::string name = (turn ? "path_" : "speed_") + run.scenario;
    const std::string png = fs::absolute(dir + "/plots/" + name + ".png").string();
    std::string title;
    std::ostringstream s;
    s << kTerminal << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key top left\nset grid\n";
    if (turn) {
      const double radius = value("turn_radius"), path = value("step_turn_path_length");
      title = run.scenario + ": top view of the torso path (truth); " +
              (!std::isnan(radius) ? "turning radius " + Fixed(radius, 2) + " m"
               : !std::isnan(path) ? "path to 90 deg " + Fixed(path, 2) + " m"
                                   : std::string("no radius measured"));
      s << "set title '" << title << "' noenhanced\nset size ratio -1\n"
        << "set xlabel 'along the initial heading [m]'\nset ylabel 'lateral [m]'\n"
        << "plot '" << derived << "' every ::1 using " << Col(d::kAlong, {}) << ":"
        << Col(d::kLateral, {}) << " with lines lw 2 title 'torso'\n";
    } else {
      namespace logs = evaluation::logs;
      const int v =
          logs::ColumnNumber(logs::ground_truth::kLog, logs::ground_truth::kV_IB_I, "", {}, {});
      const int v_cmd =
          logs::ColumnNumber(logs::plan::kLog, logs::plan::kVForward, "", {}, LegsOf(derived));
      title = run.scenario + ": speed (truth) and command; asked to stop at " +
              Fixed(value("stop_speed"), 3) + " m/s, at rest " + Fixed(value("stop_time"), 2) +
              " s and " + Fixed(value("stop_distance"), 3) + " m later";
      s << "set title '" << title << "' noenhanced\n"
        << "set xlabel 'time [s]'\nset ylabel 'speed [m/s]'\n"
        << "plot '" << truth << "' every 12::1 using 2:(sqrt(column(" << v << ")**2+column("
        << v + 1 << ")**2)) with lines title 'horizontal speed (truth)', '" << planned
        << "' every ::1 using 2:" << v_cmd << " with steps lw 2 title 'commanded forward'\n";
    }
    DrawPlot(png, s.str(), log);
    plots.push_back(png);
  }
  {
    const std::string png = fs::absolute(dir + "/plots/path.png").string();
    std::ostringstream s;
    s << kTerminal << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key outside right top\nset grid\n"
      << "set title 'top view of the torso paths (truth, initial heading frame), every trial'\n"
      << "set xlabel 'along the initial heading [m]'\nset ylabel 'lateral [m]'\nplot ";
    bool any = false;
    int color = 0;
    for (const Row& r : table) {
      ++color;
      for (const RegressRun& run : runs) {
        if (run.scenario != r.gait->scenario || !fs::exists(run.report + "/derived.csv")) continue;
        s << (any ? ", " : "") << "'" << fs::absolute(run.report + "/derived.csv").string()
          << "' every ::1 using " << Col(d::kAlong, {}) << ":" << Col(d::kLateral, {})
          << " with lines lc " << color << " "
          << (run.trial == 1 ? "title '" + r.gait->gait + "'" : std::string("notitle"));
        any = true;
      }
    }
    s << "\n";
    if (any) DrawPlot(png, s.str(), log);
    plots.push_back(png);
  }
  for (const std::string& png : plots) {
    check(fs::exists(png) && IsPng(png),
          "plot " + fs::path(png).filename().string() + " is a non-empty PNG");
  }

  // Markdown.
  std::ofstream md(dir + "/table1.md");
  md << "# Table I, simulated (`skate regress`)\n\n"
     << "Mean ± sample std over the trials of each gait; mechanical power and COT of eq. 5 from "
        "the simulator's ground truth (Σ max(τ q̇, 0) of the applied joint torques) over the "
        "window after 2 s; velocity = net displacement / time over the same window (v_avg of eq. "
        "5). Beside "
        "them the "
        "paper's Table I (real robot, configs/reference/paper_table1.csv).\n\n"
     << variation << "\n\n"
     << "| gait | scenario | trials | power [W] | velocity [m/s] | COT [-] | paper power [W] | "
        "paper velocity [m/s] | paper COT [-] |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : table) {
    const double* p = r.gait->paper;
    md << "| " << r.gait->gait << " | " << r.gait->scenario << " | " << r.power.n << " | "
       << Pm(r.power, "%.2f") << " | " << Pm(r.speed, "%.4f") << " | " << Pm(r.cot, "%.3f") << " | "
       << Pm(p[0], p[1], "%.2f") << " | " << Pm(p[2], p[3], "%.3f") << " | "
       << Pm(p[4], p[5], "%.3f") << " |\n";
  }
  char ratio[256];
  std::snprintf(ratio, sizeof(ratio),
                "\nCOT ratios: skating / trot = %.3f (paper %.3f), skating / static walk = %.3f "
                "(paper %.3f).\n",
                cot_of("skating") / cot_of("trot"), 0.121 / 0.598,
                cot_of("skating") / cot_of("static"), 0.121 / 0.987);
  md << ratio << "\n## Checks\n\n";
  for (const std::string& c : check_lines) md << "- " << c << "\n";
  md << "\n## Runs\n\nCOT (truth): eq. 5 from the simulator's ground truth at the physics rate; "
        "COT (host): the same from the host's own sensor frames (control rate) and its "
        "estimator's displacement.\n\n| scenario | trial | seed | variation | pass | power [W] | "
        "velocity [m/s] | COT (truth) | COT (host) | wall [s] | failed |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RegressRun& r : runs) {
    auto value = [&](const char* k, const char* fmt) {
      const auto it = r.values.find(k);
      if (it == r.values.end()) return std::string("n/a");
      char b[32];
      std::snprintf(b, sizeof(b), fmt, it->second);
      return std::string(b);
    };
    md << "| " << r.scenario << " | " << r.trial << " | " << r.seed << " | "
       << (r.note.empty() ? "-" : r.note) << " | "
       << (!r.have_summary ? "no summary"
           : r.pass        ? "pass"
                           : "FAIL")
       << " | " << value("mean_positive_power", "%.2f") << " | " << value("average_speed", "%.3f")
       << " | " << value("cot", "%.3f") << " | " << value("cot_estimated", "%.3f") << " | "
       << std::to_string(static_cast<int>(r.wall)) << " | " << r.failed << " |\n";
  }
  md << "\n## Figures\n\n";
  for (const std::string& png : plots) {
    md << "- ![" << fs::path(png).stem().string() << "](plots/" << fs::path(png).filename().string()
       << ")\n";
  }
  char total[96];
  std::snprintf(total, sizeof(total), "\n%zu runs in %.0f s wall.\n", runs.size(), wall);
  md << total;
  std::ofstream checks(dir + "/checks.txt");
  for (const std::string& c : check_lines) checks << c << "\n";
  md.close();
  WriteRegressIndex(o, runs, plots);  // index.html: every run's replay, Table I, the figures
  return problems;
}

}  // namespace skate::tools
