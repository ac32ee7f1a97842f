// `skate sweep SPEC.xml`: every job of a sweep spec (sweep_spec.h) as one `skate run
// --inprocess` child (the in-process runner: no DDS, hence no domain to allocate and nothing a
// result could depend on; deterministic; faster), through regress's job pool; then sweep.csv,
// summary.md and the robustness maps (sweep_report.h). `--shard I/N` runs jobs k with
// k mod N == I; `skate sweep merge` joins shards; `--slurm` / `--k8s` (sweep_cluster.h).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "child_process.h"
#include "commands.h"
#include "job_pool.h"
#include "skate/evaluation/summaries.h"
#include "sweep_cluster.h"
#include "sweep_index.h"
#include "sweep_report.h"
#include "sweep_spec.h"
#include "sweep_variant.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string spec;
  std::string out;
  int jobs{0};
  std::string shard;      // "I/N"
  std::string log_level;  // overrides the spec's
  bool slurm{false}, k8s{false};
  int shards{2};
  std::string partition;
  int array_max{0};
  std::string image{"skate:latest"};
  std::vector<std::string> merge_dirs;
  std::string status_dir;
};

void WriteDone(const std::string& dir, const SweepInfo& info, std::size_t jobs, double wall) {
  const nlohmann::json j = {
      {"shard", info.shard}, {"shards", info.shards}, {"jobs", jobs}, {"wall_s", wall}};
  std::ofstream(dir + "/done.json") << j.dump(2) << "\n";
}

// The row of a finished job from its summary.json (a missing one: the run had no result).
SweepRow RowOf(const SweepJob& job, const std::string& report, int exit_code, double wall) {
  SweepRow row;
  row.job = job.index;
  row.values = job.values;
  row.seed = job.seed;
  row.exit_code = exit_code;
  row.wall = wall;
  try {
    const evaluation::RunSummary s =
        evaluation::ReadRunSummary(report + "/" + evaluation::RunSummary::kFile);
    row.pass = s.pass;
    row.metrics = s.metrics;
    for (const std::string& f : s.failed) row.failed += (row.failed.empty() ? "" : "; ") + f;
  } catch (const std::exception&) {
    row.pass = false;
    row.failed = "no summary (skate run " + DescribeExit(exit_code) + ")";
  }
  return row;
}

void TrimLogs(const std::string& report, SweepLogLevel level) {
  std::error_code ec;
  if (level == SweepLogLevel::kNone) {
    fs::remove_all(report, ec);
  } else if (level == SweepLogLevel::kSummary) {
    for (const auto& e : fs::directory_iterator(report, ec)) {
      if (e.path().extension() == ".csv") fs::remove(e.path(), ec);
    }
  }
}

int RunSweep(const SweepOptions& o) {
  SweepSpec spec;
  int shard = 0, shards = 1;
  try {
    spec = LoadSweepSpec(o.spec);
    if (!o.shard.empty()) {
      const std::size_t slash = o.shard.find('/');
      std::size_t used_a = 0, used_b = 0;
      shard = std::stoi(o.shard.substr(0, slash), &used_a);
      shards = std::stoi(o.shard.substr(slash + 1), &used_b);
      if (slash == std::string::npos || used_a != slash || used_b != o.shard.size() - slash - 1 ||
          shards < 1 || shard < 0 || shard >= shards) {
        throw std::invalid_argument("");
      }
    }
  } catch (const std::invalid_argument&) {
    std::fprintf(stderr, "skate sweep: --shard expects I/N with 0 <= I < N, got '%s'\n",
                 o.shard.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate sweep: %s\n", e.what());
    return 2;
  }
  if (!o.log_level.empty()) {
    spec.log_level = o.log_level == "none"   ? SweepLogLevel::kNone
                     : o.log_level == "full" ? SweepLogLevel::kFull
                                             : SweepLogLevel::kSummary;
  }
  const std::string out = fs::absolute(o.out.empty() ? "report/sweep/" + spec.name : o.out);
  const int parallel =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (o.slurm || o.k8s) {
    ClusterOptions c{spec.file,   out,         o.shards,        parallel,
                     o.partition, o.array_max, ExecutablePath()};
    return o.slurm ? SubmitSlurm(c) : WriteKubernetes(c, o.image);
  }
  const SweepInfo info = InfoOf(spec, shard, shards);
  std::vector<SweepJob> jobs;
  for (std::size_t k = static_cast<std::size_t>(shard); k < spec.JobCount();
       k += static_cast<std::size_t>(shards)) {
    jobs.push_back(JobOf(spec, k));
  }
  fs::create_directories(out + "/runs");
  fs::remove(out + "/done.json");
  // A swept plugin parameter its plugin does not take fails here, once, naming the spec's line,
  // not in every job.
  if (!jobs.empty()) {
    const std::string check = out + "/runs/configure_check";
    try {
      CheckJobConfigures(spec, jobs.front(), check);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skate sweep: %s\n", e.what());
      fs::remove_all(check);
      return 2;
    }
    fs::remove_all(check);
  }
  WriteSweepInfo(out + "/sweep.json", info);
  std::fprintf(stderr, "skate sweep: %s, shard %d/%d: %zu of %zu jobs, %d at a time, in %s\n",
               spec.name.c_str(), shard, shards, jobs.size(), spec.JobCount(), parallel,
               out.c_str());
  const std::string self = ExecutablePath();
  auto report_of = [&](const SweepJob& job) {
    char name[32];
    std::snprintf(name, sizeof name, "job_%06zu", job.index);
    return out + "/runs/" + name;
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SweepRow> rows;
  try {
    RunJobPool(
        jobs.size(), parallel,
        [&](std::size_t i) {
          const std::string report = report_of(jobs[i]);
          fs::create_directories(report);
          // The scenario, or the job's copy with its commands, world or robot config edited.
          const std::string scenario = WriteJobScenario(spec, jobs[i], report);
          std::vector<std::string> args = {self,      "run",      scenario, "--inprocess",
                                           "--quiet", "--report", report};
          const std::vector<std::string> options = RunOptionsOf(spec, jobs[i]);
          args.insert(args.end(), options.begin(), options.end());
          return PoolJob{args, {report + "/run.json", report + "/run.log"}};
        },
        [&](const PoolJobDone& d) {
          const SweepJob& job = jobs[d.index];
          const std::string report = report_of(job);
          rows.push_back(RowOf(job, report, d.exit_code, d.wall));
          TrimLogs(report, spec.log_level);
          std::string what;
          for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
            what += " " + spec.parameters[p].name + "=" + FormatValue(job.values[p]);
          }
          std::fprintf(stderr,
                       "[%zu/%zu, %zu running, ETA %.0f s] job %zu%s seed %lld: %s (%.1f s)\n",
                       d.finished, d.total, d.running, d.eta, job.index, what.c_str(), job.seed,
                       rows.back().pass ? "pass" : ("FAIL: " + rows.back().failed).c_str(), d.wall);
        });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate sweep: %s\n", e.what());
    return 3;
  }
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.job < b.job; });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    WriteSweepCsv(out + "/sweep.csv", info, rows);
    if (shards == 1) {
      WriteSweepSummary(out, info);
      WriteSweepIndex(out, info);
    }
    WriteDone(out, info, rows.size(), wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate sweep: %s\n", e.what());
    return 3;
  }
  const auto passed =
      std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.pass; });
  std::fprintf(stderr, "skate sweep: %zu jobs in %.1f s (%ld pass); %s/%s\n", rows.size(), wall,
               static_cast<long>(passed), out.c_str(), shards == 1 ? "summary.md" : "sweep.csv");
  return 0;
}

int RunMerge(const std::vector<std::string>& dirs, const std::string& out_dir) {
  try {
    std::vector<SweepRow> rows;
    SweepInfo first;
    std::vector<bool> seen;
    for (const std::string& dir : dirs) {
      const SweepInfo info = ReadSweepInfo(dir + "/sweep.json");
      if (!fs::exists(dir + "/done.json")) {
        throw std::runtime_error(dir + ": no done-marker (done.json): the shard has not finished");
      }
      if (seen.empty()) {
        first = info;
        seen.assign(static_cast<std::size_t>(info.shards), false);
      } else if (!SameSweep(first, info) || info.shards != first.shards) {
        throw std::runtime_error(dir + ": a shard of another sweep than " + dirs.front());
      }
      if (seen[static_cast<std::size_t>(info.shard)]) {
        throw std::runtime_error(dir + ": shard " + std::to_string(info.shard) + " given twice");
      }
      seen[static_cast<std::size_t>(info.shard)] = true;
      for (const SweepRow& r : ReadSweepCsv(dir + "/sweep.csv", info)) {
        if (r.job % static_cast<std::size_t>(info.shards) != static_cast<std::size_t>(info.shard)) {
          throw std::runtime_error(dir + ": job " + std::to_string(r.job) + " is not shard " +
                                   std::to_string(info.shard) + "'s");
        }
        rows.push_back(r);
      }
    }
    for (std::size_t s = 0; s < seen.size(); ++s) {
      if (!seen[s]) throw std::runtime_error("shard " + std::to_string(s) + " is missing");
    }
    std::sort(rows.begin(), rows.end(),
              [](const SweepRow& a, const SweepRow& b) { return a.job < b.job; });
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].job != k) throw std::runtime_error("job " + std::to_string(k) + " is missing");
    }
    if (rows.size() != first.jobs) {
      throw std::runtime_error("the shards hold " + std::to_string(rows.size()) + " of " +
                               std::to_string(first.jobs) + " jobs");
    }
    SweepInfo merged = first;
    merged.shard = 0;
    merged.shards = 1;
    fs::create_directories(out_dir);
    WriteSweepInfo(out_dir + "/sweep.json", merged);
    WriteSweepCsv(out_dir + "/sweep.csv", merged, rows);
    WriteSweepSummary(out_dir, merged);
    WriteSweepIndex(out_dir, merged, dirs);
    double wall = 0.0;
    for (const SweepRow& r : rows) wall += r.wall;
    WriteDone(out_dir, merged, rows.size(), wall);
    std::fprintf(stderr, "skate sweep merge: %zu shards, %zu jobs; %s/summary.md\n", dirs.size(),
                 rows.size(), out_dir.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate sweep merge: %s\n", e.what());
    return 2;
  }
}

}  // namespace

Command AddSweepCommand(CLI::App* parent) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* app = parent->add_subcommand(
      "sweep", "Run a parameter sweep (SPEC.xml): CSV, Markdown summary, robustness maps");
  app->require_subcommand(0, 1);
  app->add_option("spec", o->spec, "Sweep spec XML (docs/sweep.md)");
  app->add_option("-o,--output", o->out, "Output folder (default report/sweep/<name>)");
  app->add_option("-j,--jobs", o->jobs, "Runs at a time (default: the machine's cores)")
      ->check(CLI::Range(1, 256));
  app->add_option("--shard", o->shard, "Run only shard I of N (jobs k with k mod N == I)");
  app->add_option("--log-level", o->log_level, "Logs kept per run: none, summary (default), full")
      ->check(CLI::IsMember({"none", "summary", "full"}));
  app->add_flag("--slurm", o->slurm, "Submit as a Slurm job array plus a merge job (sbatch)");
  app->add_flag("--k8s", o->k8s, "Write a Kubernetes Indexed Job manifest and a merge Job");
  app->add_option("--shards", o->shards, "Shards (array tasks, Indexed Job completions)")
      ->check(CLI::Range(1, 100000));
  app->add_option("--partition", o->partition, "Slurm partition (default: the default one)");
  app->add_option("--array-max", o->array_max, "At most M array tasks at a time (Slurm %M)")
      ->check(CLI::Range(1, 100000));
  app->add_option("--image", o->image, "Container image of the Kubernetes jobs");
  CLI::App* merge = app->add_subcommand("merge", "Merge shard folders into one report");
  merge->add_option("dirs", o->merge_dirs, "Shard folders")->required();
  merge->add_option("-o,--output", o->out, "Report folder")->required();
  CLI::App* status = app->add_subcommand("status", "Progress of a submitted sweep");
  status->add_option("dir", o->status_dir, "The sweep's output folder")->required();
  return {app, [o, merge, status](const std::vector<std::string>&) {
            if (merge->parsed()) return RunMerge(o->merge_dirs, o->out);
            if (status->parsed()) return SweepStatus(o->status_dir);
            if (o->spec.empty()) {
              std::fprintf(stderr, "skate sweep: expected SPEC.xml, merge or status\n");
              return 2;
            }
            if (o->slurm && o->k8s) {
              std::fprintf(stderr, "skate sweep: --slurm or --k8s, not both\n");
              return 2;
            }
            return RunSweep(*o);
          }};
}

}  // namespace skate::tools
