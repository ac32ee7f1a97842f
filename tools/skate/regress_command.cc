// `skate regress`: every scenario of configs/scenarios through `skate run` (as many at a time as
// the machine has cores; each run leases its own DDS domain), the Table I gaits (the paper's
// skating on wheels, static walk and trot, and skating on ice) five times each with varied
// seeds (IMU noise) and ground friction, then a report folder: Table I in Markdown and CSV
// beside the paper's numbers, the COT bands and ratios checked, and gnuplot figures.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include "child_process.h"
#include "commands.h"
#include "job_pool.h"
#include "regress_report.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/provenance.h"
#include "skate/evaluation/summaries.h"
#include "skate/runtime/exit_codes.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

// The conditions of trial k (1-based) of a Table I gait: trial 1 is the scenario as written;
// later trials scale every contact's friction (±10 %, ±5 %), turn the robot at t = 0 (±2°, ±1°)
// and give the simulated robot what the controller's model does not know: link masses ±5 %, or
// a 2.5 kg payload on the torso ahead of its centre. (Measured limit, not a tuning gap: at or
// behind the centre the same payload fails wheels_straight, hind claws touching outside the
// push 1.8-4.5 % of the glide. During a hind swing the other hind knee holds the torso at its
// 40 N·m effort limit: 25 % of those ticks without payload, 81 % with this trial's, 91 % with
// it at the centre, 100 % behind; the QP has no freedom left with three gliding contacts, the
// torso sags and pitches up, and the swinging skate's toe claw meets the ground. Trial 5
// varies the link masses instead.)
struct TrialConditions {
  double friction_scale;
  double initial_yaw_deg;
  double link_mass_scale;
  double payload_mass;
  double payload_x, payload_y, payload_z;  // m, in B
};
constexpr TrialConditions kTrials[] = {
    {1.00, 0.0, 1.00, 0.0, 0.0, 0.0, 0.0},      {0.90, 2.0, 1.05, 0.0, 0.0, 0.0, 0.0},
    {1.10, -1.0, 1.00, 2.5, 0.05, -0.03, 0.08}, {0.95, -2.0, 0.95, 0.0, 0.0, 0.0, 0.0},
    {1.05, 1.0, 0.97, 0.0, 0.0, 0.0, 0.0},
};
const TrialConditions& Trial(int trial) { return kTrials[(trial - 1) % 5]; }

// The simulator options of a run's conditions (passed on by `skate run`).
std::vector<std::string> SimOptionsOf(const RegressRun& run) {
  std::vector<std::string> out;
  char text[64];
  if (run.friction_scale != 1.0) {
    std::snprintf(text, sizeof text, "%.4f", run.friction_scale);
    out.insert(out.end(), {"--friction-scale", text});
  }
  if (run.link_mass_scale != 1.0) {
    std::snprintf(text, sizeof text, "%.4f", run.link_mass_scale);
    out.insert(out.end(), {"--link-mass-scale", text});
  }
  if (run.payload_mass > 0.0) {
    out.push_back("--payload");
    for (double v :
         {run.payload_mass, run.payload_p_B[0], run.payload_p_B[1], run.payload_p_B[2]}) {
      std::snprintf(text, sizeof text, "%.4f", v);
      out.push_back(text);
    }
  }
  return out;
}

struct Job {
  RegressRun run;
  std::string scenario_file;
};

// One `skate run` of the job; it leases its own DDS domain.
PoolJob RunOf(const std::string& self, const Job& job) {
  std::vector<std::string> args = {self,
                                   "run",
                                   job.scenario_file,
                                   "--quiet",
                                   "--seed",
                                   std::to_string(job.run.seed),
                                   "--initial-yaw",
                                   std::to_string(job.run.initial_yaw_deg),
                                   "--report",
                                   job.run.report};
  const std::vector<std::string> sim = SimOptionsOf(job.run);
  args.insert(args.end(), sim.begin(), sim.end());
  return {args, {job.run.report + "/run.json", job.run.report + "/run.log"}};
}

void ReadSummary(RegressRun* run) {
  const std::string path = run->report + "/" + evaluation::RunSummary::kFile;
  if (!fs::exists(path)) return;
  try {
    const evaluation::RunSummary summary = evaluation::ReadRunSummary(path);
    run->have_summary = true;
    run->pass = summary.pass;
    run->values = summary.metrics;
    run->failed.clear();
    for (const std::string& f : summary.failed) {
      run->failed += (run->failed.empty() ? "" : "; ") + f;
    }
  } catch (const std::exception& e) {
    run->have_summary = false;
    run->failed = e.what();
  }
}

}  // namespace

int RunRegress(const RegressOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RegressReference reference;
  std::vector<Job> pending;
  try {
    reference = LoadRegressReference(o.configs + "/reference");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(o.configs + "/scenarios")) {
      if (e.path().extension() == ".xml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (!o.only.empty()) {
      std::erase_if(files, [&](const fs::path& p) {
        return std::find(o.only.begin(), o.only.end(), p.stem().string()) == o.only.end();
      });
    }
    if (files.empty()) throw std::runtime_error("no scenarios in " + o.configs + "/scenarios");
    fs::create_directories(o.report + "/runs");
    // The report's provenance: the build, the command line, the scenarios and references used
    // (every run's folder holds its own, with its robot, URDF and world).
    evaluation::Provenance provenance = evaluation::StartProvenance(o.command_line);
    for (const fs::path& file : files) evaluation::AddInput("scenario", file.string(), &provenance);
    for (const char* ref : {"paper_table1.csv", "cot_bands.csv"}) {
      evaluation::AddInput("reference", o.configs + "/reference/" + ref, &provenance);
    }
    evaluation::WriteProvenance(o.report + "/" + evaluation::Provenance::kFile, provenance);
    for (const fs::path& file : files) {
      const ScenarioConfig scenario = LoadScenario(file.string());
      const RegressGait* gait = reference.GaitOfScenario(scenario.name);
      const int trials = gait ? std::max(1, o.trials) : 1;
      for (int t = 1; t <= trials; ++t) {
        Job job;
        job.run.scenario = scenario.name;
        job.run.gait = gait ? gait->gait : "";
        job.run.trial = t;
        // Trial 1 is the scenario as written (its seed, its world); later ones vary.
        job.run.seed = static_cast<long long>(scenario.seed) + (t - 1);
        job.run.report = o.report + "/runs/" + scenario.name + "_trial" + std::to_string(t);
        fs::create_directories(job.run.report);
        job.scenario_file = scenario.file;
        if (gait && o.vary_conditions) {
          const TrialConditions& c = Trial(t);
          job.run.friction_scale = c.friction_scale;
          job.run.initial_yaw_deg = c.initial_yaw_deg;
          job.run.link_mass_scale = c.link_mass_scale;
          job.run.payload_mass = c.payload_mass;
          job.run.payload_p_B = {c.payload_x, c.payload_y, c.payload_z};
        }
        job.run.note = DescribeConditions(job.run);
        pending.push_back(job);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate regress: %s\n", e.what());
    return 2;
  }

  const std::string self = ExecutablePath();
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<RegressRun> done;
  const size_t total = pending.size();
  std::fprintf(stderr, "skate regress: %zu runs, %d at a time, report in %s\n", total, jobs,
               o.report.c_str());
  try {
    RunJobPool(
        total, jobs, [&](size_t k) { return RunOf(self, pending[k]); },
        [&](const PoolJobDone& d) {
          Job& job = pending[d.index];
          job.run.exit_code = d.exit_code;
          job.run.wall = d.wall;
          ReadSummary(&job.run);
          std::fprintf(
              stderr,
              "[%2zu/%zu, %zu running, ETA %.0f s] %-26s trial %d seed %lld yaw %+.0f°%s%s: "
              "%s (%.1f s wall)%s%s\n",
              d.finished, total, d.running, d.eta, job.run.scenario.c_str(), job.run.trial,
              job.run.seed, job.run.initial_yaw_deg, job.run.note.empty() ? "" : ", ",
              job.run.note.c_str(),
              !job.run.have_summary ? "NO SUMMARY"
              : job.run.pass        ? "pass"
                                    : "FAIL",
              job.run.wall, job.run.pass || job.run.failed.empty() ? "" : " failed: ",
              job.run.pass ? "" : job.run.failed.c_str());
          done.push_back(job.run);
        });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate regress: %s\n", e.what());
    return 3;
  }
  std::sort(done.begin(), done.end(), [](const RegressRun& a, const RegressRun& b) {
    return a.scenario != b.scenario ? a.scenario < b.scenario : a.trial < b.trial;
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::string> problems;
  try {
    problems = WriteRegressReport(o, reference, done, wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate regress: %s\n", e.what());
    return 3;
  }
  std::fprintf(stderr, "skate regress: %zu runs in %.0f s; report %s/table1.md\n", done.size(),
               wall, o.report.c_str());
  for (const std::string& p : problems)
    std::fprintf(stderr, "skate regress: CHECK %s\n", p.c_str());
  if (o.check && !problems.empty()) return 1;
  return 0;
}

Command AddRegressCommand(CLI::App* parent) {
  auto o = std::make_shared<RegressOptions>();
  auto fixed_conditions = std::make_shared<bool>(false);
  CLI::App* app = parent->add_subcommand(
      "regress",
      "Run every scenario (Table I gaits several times), write Table I and figures (gnuplot)");
  app->add_option("--configs", o->configs,
                  "Folder with scenarios/ and reference/ (default ./configs)");
  app->add_option("--report", o->report, "Report folder (default report/regress)");
  app->add_option("--trials", o->trials, "Trials per Table I gait (default 5)")
      ->check(CLI::Range(1, 50));
  app->add_option("-j,--jobs", o->jobs, "Runs at a time (default: the machine's cores)")
      ->check(CLI::Range(1, 64));
  app->add_option("--only", o->only, "Only these scenarios (names)");
  app->add_flag("--fixed-conditions", *fixed_conditions,
                "Run every trial as the scenario is written (default: trials 2..5 vary friction "
                "±10 %, heading ±2°, link masses ±3-5 % or a 2.5 kg payload ahead)");
  app->add_flag("--check", o->check,
                "Exit 1 unless every trial passes its scenario's criteria, the COT bands and "
                "ratios hold, every Table I cell has a spread and every plot is a PNG");
  app->add_option("--known-gap", o->known_gaps,
                  "A band/ratio check known to fail (an open issue): reported, must still "
                  "fail; repeatable");
  return {app, [o, fixed_conditions](const std::vector<std::string>& argv) {
            o->vary_conditions = !*fixed_conditions;
            o->command_line = argv;
            return RunRegress(*o);
          }};
}

}  // namespace skate::tools
