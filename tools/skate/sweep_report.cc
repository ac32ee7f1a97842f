#include "sweep_report.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "child_process.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string Number(double v) { return std::isfinite(v) ? FormatValue(v) : ""; }

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Success rate and mean COT of a group of rows (COT over its passing runs).
struct Cell {
  int runs{0}, passed{0};
  std::vector<double> cot;
  double Rate() const {
    return runs > 0 ? static_cast<double>(passed) / runs : std::numeric_limits<double>::quiet_NaN();
  }
};
void Add(const SweepRow& r, Cell* cell) {
  ++cell->runs;
  if (!r.pass) return;
  ++cell->passed;
  const auto cot = r.metrics.find("cot");
  if (cot != r.metrics.end() && std::isfinite(cot->second)) cell->cot.push_back(cot->second);
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

int IndexOf(const SweepInfo& info, const std::string& name) {
  for (std::size_t i = 0; i < info.parameters.size(); ++i) {
    if (info.parameters[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int ValueIndex(const SweepParameter& p, double v) {
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    if (FormatValue(p.values[i]) == FormatValue(v)) return static_cast<int>(i);
  }
  return -1;
}

// One map: gnuplot draws the cells (`with image`), their values and the colour box.
void WriteMap(const std::string& dir, const std::string& stem, const std::string& title,
              const SweepParameter& px, const SweepParameter& py,
              const std::vector<std::vector<double>>& cells, double lo, double hi, int digits,
              bool high_is_good) {
  // The parameters' values ascending (the layout docs/sweep.md documents).
  std::vector<int> ox(px.values.size()), oy(py.values.size());
  for (std::size_t i = 0; i < ox.size(); ++i) ox[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < oy.size(); ++i) oy[i] = static_cast<int>(i);
  std::sort(ox.begin(), ox.end(), [&](int a, int b) { return px.values[a] < px.values[b]; });
  std::sort(oy.begin(), oy.end(), [&](int a, int b) { return py.values[a] < py.values[b]; });
  const std::string data = dir + "/" + stem + ".dat";
  {
    std::ofstream out(data);
    for (std::size_t j = 0; j < oy.size(); ++j) {
      for (std::size_t i = 0; i < ox.size(); ++i) {
        const double v = cells[static_cast<std::size_t>(ox[i])][static_cast<std::size_t>(oy[j])];
        out << i << ' ' << j << ' ' << (std::isfinite(v) ? Fixed(v, 6) : "NaN") << ' '
            << (std::isfinite(v) ? Fixed(v, digits) : "\"\"") << '\n';
      }
    }
  }
  std::ostringstream tics_x, tics_y;
  for (std::size_t i = 0; i < ox.size(); ++i) {
    tics_x << (i ? ", " : "") << '"' << FormatValue(px.values[static_cast<std::size_t>(ox[i])])
           << "\" " << i;
  }
  for (std::size_t j = 0; j < oy.size(); ++j) {
    tics_y << (j ? ", " : "") << '"' << FormatValue(py.values[static_cast<std::size_t>(oy[j])])
           << "\" " << j;
  }
  // Values are printed in a cell above its centre (the centre pixel keeps the cell's colour)
  // when the cell has room for them.
  const bool labels = 520.0 / static_cast<double>(ox.size()) >= 60.0 &&
                      450.0 / static_cast<double>(oy.size()) >= 48.0;
  const std::string script = dir + "/" + stem + ".gp";
  {
    std::ofstream gp(script);
    gp << "set terminal png truecolor size 800,600 font \",11\"\n"
       << "set output '" << dir << "/" << stem << ".png'\n"
       << "set lmargin at screen 0.15\nset rmargin at screen 0.80\n"
       << "set bmargin at screen 0.15\nset tmargin at screen 0.90\n"
       << (high_is_good ? "set palette defined (0 \"#d73027\", 1 \"#1a9850\")\n"
                        : "set palette defined (0 \"#1a9850\", 1 \"#d73027\")\n")
       << "set cbrange [" << Fixed(lo, 9) << ":" << Fixed(hi, 9) << "]\n"
       << "set xrange [-0.5:" << ox.size() - 0.5 << "]\n"
       << "set yrange [-0.5:" << oy.size() - 0.5 << "]\n"
       << "set xtics (" << tics_x.str() << ")\nset ytics (" << tics_y.str() << ")\n"
       << "set xlabel \"" << px.name << "\" noenhanced\nset ylabel \"" << py.name
       << "\" noenhanced\nset title \"" << title << "\" noenhanced\n"
       << "plot '" << data << "' using 1:2:3 with image notitle";
    if (labels) gp << ", '' using 1:2:4 with labels offset 0,1.5 notitle";
    gp << "\n";
  }
  const pid_t pid =
      Spawn({"/usr/bin/env", "gnuplot", script}, {dir + "/gnuplot.log", dir + "/gnuplot.log"});
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed on " + script + " (see " + dir + "/gnuplot.log)");
  }
}

}  // namespace

SweepInfo InfoOf(const SweepSpec& spec, int shard, int shards) {
  SweepInfo info;
  info.name = spec.name;
  info.spec_file = spec.file;
  info.scenario = spec.scenario;
  info.parameters = spec.parameters;
  info.seed_count = spec.seed_count;
  info.seed_base = static_cast<long long>(spec.seed_base);
  info.map_x = spec.map_x;
  info.map_y = spec.map_y;
  info.log_level = ToString(spec.log_level);
  info.jobs = spec.JobCount();
  info.shard = shard;
  info.shards = shards;
  return info;
}

void WriteSweepInfo(const std::string& path, const SweepInfo& info) {
  json j;
  j["name"] = info.name;
  j["spec"] = info.spec_file;
  j["scenario"] = info.scenario;
  j["parameters"] = json::array();
  for (const SweepParameter& p : info.parameters) {
    j["parameters"].push_back({{"name", p.name}, {"values", p.values}});
  }
  j["seed_count"] = info.seed_count;
  j["seed_base"] = info.seed_base;
  j["map"] = {info.map_x, info.map_y};
  j["log_level"] = info.log_level;
  j["jobs"] = info.jobs;
  j["shard"] = info.shard;
  j["shards"] = info.shards;
  std::ofstream(path) << j.dump(2) << "\n";
}

SweepInfo ReadSweepInfo(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    const json j = json::parse(in);
    SweepInfo info;
    info.name = j.at("name");
    info.spec_file = j.at("spec");
    info.scenario = j.at("scenario");
    for (const json& p : j.at("parameters")) {
      info.parameters.push_back({p.at("name"), p.at("values").get<std::vector<double>>(), 0});
    }
    info.seed_count = j.at("seed_count");
    info.seed_base = j.at("seed_base");
    info.map_x = j.at("map").at(0);
    info.map_y = j.at("map").at(1);
    info.log_level = j.at("log_level");
    info.jobs = j.at("jobs");
    info.shard = j.at("shard");
    info.shards = j.at("shards");
    return info;
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not a sweep description (" + e.what() + ")");
  }
}

bool SameSweep(const SweepInfo& a, const SweepInfo& b) {
  if (a.name != b.name || a.scenario != b.scenario || a.seed_count != b.seed_count ||
      a.seed_base != b.seed_base || a.map_x != b.map_x || a.map_y != b.map_y || a.jobs != b.jobs ||
      a.parameters.size() != b.parameters.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    if (a.parameters[i].name != b.parameters[i].name ||
        a.parameters[i].values != b.parameters[i].values) {
      return false;
    }
  }
  return true;
}

void WriteSweepCsv(const std::string& path, const SweepInfo& info,
                   const std::vector<SweepRow>& rows) {
  std::set<std::string> metric_names;
  for (const SweepRow& r : rows) {
    for (const auto& [name, value] : r.metrics) metric_names.insert(name);
  }
  std::ofstream out(path);
  out << "job";
  for (const SweepParameter& p : info.parameters) out << ',' << p.name;
  out << ",seed,pass,exit_code,failed,wall_s";
  for (const std::string& m : metric_names) out << ',' << m;
  out << '\n';
  for (const SweepRow& r : rows) {
    out << r.job;
    for (double v : r.values) out << ',' << Number(v);
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.3f", r.wall);
    out << ',' << r.seed << ',' << (r.pass ? 1 : 0) << ',' << r.exit_code << ',' << Quote(r.failed)
        << ',' << wall;
    for (const std::string& m : metric_names) {
      const auto it = r.metrics.find(m);
      out << ',' << (it == r.metrics.end() ? "" : Number(it->second));
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

std::vector<SweepRow> ReadSweepCsv(const std::string& path, const SweepInfo& info) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  const std::size_t np = info.parameters.size();
  const std::size_t fixed = 1 + np + 5;  // job, parameters, seed, pass, exit_code, failed, wall_s
  if (header.size() < fixed || header[0] != "job") {
    throw std::runtime_error(path + ":1: expected the header of a sweep.csv");
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (header[1 + i] != info.parameters[i].name) {
      throw std::runtime_error(path + ":1: column " + std::to_string(i + 2) + " should be " +
                               info.parameters[i].name);
    }
  }
  std::vector<SweepRow> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected " +
                               std::to_string(header.size()) + " columns");
    }
    try {
      SweepRow r;
      r.job = std::stoul(cells[0]);
      for (std::size_t i = 0; i < np; ++i) r.values.push_back(std::stod(cells[1 + i]));
      r.seed = std::stoll(cells[1 + np]);
      r.pass = cells[2 + np] == "1";
      r.exit_code = std::stoi(cells[3 + np]);
      r.failed = cells[4 + np];
      r.wall = std::stod(cells[5 + np]);
      for (std::size_t c = fixed; c < cells.size(); ++c) {
        if (!cells[c].empty()) r.metrics[header[c]] = std::stod(cells[c]);
      }
      rows.push_back(r);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected numbers in the job, parameter, seed and metric columns");
    }
  }
  return rows;
}

void WriteSweepSummary(const std::string& dir, const SweepInfo& info) {
  const std::vector<SweepRow> rows = ReadSweepCsv(dir + "/sweep.csv", info);
  Cell all;
  for (const SweepRow& r : rows) Add(r, &all);
  std::ofstream md(dir + "/summary.md");
  md << "# Sweep " << info.name << "\n\n"
     << "Scenario `" << fs::path(info.scenario).filename().string() << "`, " << rows.size()
     << " jobs (" << info.seed_count << " seeds per combination, base seed " << info.seed_base
     << "): " << all.passed << " pass, success rate " << Fixed(all.Rate(), 3)
     << ", mean COT of the passing runs " << Fixed(Mean(all.cot), 4) << ".\n";
  for (std::size_t p = 0; p < info.parameters.size(); ++p) {
    const SweepParameter& param = info.parameters[p];
    md << "\n## " << param.name << "\n\n| value | runs | pass | success rate | mean COT |\n"
       << "|---|---|---|---|---|\n";
    std::vector<Cell> cells(param.values.size());
    for (const SweepRow& r : rows) {
      const int v = ValueIndex(param, r.values[p]);
      if (v >= 0) Add(r, &cells[static_cast<std::size_t>(v)]);
    }
    for (std::size_t v = 0; v < cells.size(); ++v) {
      md << "| " << FormatValue(param.values[v]) << " | " << cells[v].runs << " | "
         << cells[v].passed << " | " << Fixed(cells[v].Rate(), 3) << " | "
         << Fixed(Mean(cells[v].cot), 4) << " |\n";
    }
  }
  // How often each criterion failed (its name: the text before the first space or colon).
  std::map<std::string, int> failures;
  for (const SweepRow& r : rows) {
    std::istringstream in(r.failed);
    std::string item;
    while (std::getline(in, item, ';')) {
      const std::size_t start = item.find_first_not_of(' ');
      if (start == std::string::npos) continue;
      const std::string name = item.substr(start, item.find_first_of(" :", start) - start);
      ++failures[name];
    }
  }
  md << "\n## Failing criteria\n\n";
  if (failures.empty()) md << "None.\n";
  for (const auto& [name, count] : failures) md << "- `" << name << "`: " << count << " runs\n";
  const int ix = IndexOf(info, info.map_x), iy = IndexOf(info, info.map_y);
  if (ix < 0 || iy < 0) return;
  const SweepParameter& px = info.parameters[static_cast<std::size_t>(ix)];
  const SweepParameter& py = info.parameters[static_cast<std::size_t>(iy)];
  std::vector<std::vector<Cell>> grid(px.values.size(), std::vector<Cell>(py.values.size()));
  for (const SweepRow& r : rows) {
    const int a = ValueIndex(px, r.values[static_cast<std::size_t>(ix)]);
    const int b = ValueIndex(py, r.values[static_cast<std::size_t>(iy)]);
    if (a >= 0 && b >= 0) Add(r, &grid[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]);
  }
  std::vector<std::vector<double>> rate(px.values.size()), cot(px.values.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t a = 0; a < grid.size(); ++a) {
    for (const Cell& c : grid[a]) {
      rate[a].push_back(c.Rate());
      cot[a].push_back(Mean(c.cot));
      if (std::isfinite(cot[a].back())) {
        lo = std::min(lo, cot[a].back());
        hi = std::max(hi, cot[a].back());
      }
    }
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-9) lo -= 0.05, hi += 0.05;
  fs::create_directories(dir + "/maps");
  WriteMap(dir + "/maps", "success_rate", "success rate (" + info.name + ")", px, py, rate, 0.0,
           1.0, 2, true);
  WriteMap(dir + "/maps", "cot", "mean COT of the passing runs (" + info.name + ")", px, py, cot,
           lo, hi, 3, false);
  md << "\n## Robustness maps\n\n"
     << "Over " << px.name << " (x) and " << py.name << " (y), every other parameter and the "
     << "seeds aggregated: `maps/success_rate.png`, `maps/cot.png` (COT range " << Fixed(lo, 4)
     << " to " << Fixed(hi, 4) << ").\n";
}

}  // namespace skate::tools
