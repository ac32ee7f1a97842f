#include "sweep_cluster.h"

#include <fcntl.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "child_process.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs a command, its stdout in a file; returns the exit code and the output.
int Capture(const std::vector<std::string>& args, const std::string& out_file, std::string* out) {
  pid_t pid = -1;
  try {
    pid = Spawn(args, {out_file, out_file + ".err"});
  } catch (const std::exception&) {
    return 127;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream in(out_file);
  std::ostringstream text;
  text << in.rdbuf();
  *out = text.str();
  while (!out->empty() && (out->back() == '\n' || out->back() == ' ')) out->pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Joins pieces (GCC 12 at -O3 warns falsely, -Wrestrict, on "literal" + std::string chains).
std::string Cat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view p : pieces) out.append(p);
  return out;
}

std::string ShardCommand(const ClusterOptions& o, const std::string& index) {
  return Cat({"\"", o.skate, "\" sweep \"", o.spec, "\" --shard ", index, "/",
              std::to_string(o.shards), " -j ", std::to_string(o.jobs_per_shard), " -o \"", o.out,
              "/shards/", index, "\""});
}

std::string MergeCommand(const ClusterOptions& o) {
  std::string dirs;
  for (int i = 0; i < o.shards; ++i)
    dirs += Cat({" \"", o.out, "/shards/", std::to_string(i), "\""});
  return Cat({"\"", o.skate, "\" sweep merge", dirs, " -o \"", o.out, "\""});
}

}  // namespace

int SubmitSlurm(const ClusterOptions& o) {
  const std::string dir = o.out + "/slurm";
  fs::create_directories(dir);
  fs::create_directories(o.out + "/shards");
  // The array task's index is its shard: job k belongs to shard k mod N, whatever ran it.
  {
    std::ofstream sh(dir + "/array.sh");
    sh << "#!/bin/bash\n#SBATCH --job-name=skate-sweep\n#SBATCH --cpus-per-task="
       << o.jobs_per_shard << "\nset -euo pipefail\n"
       << "exec " << ShardCommand(o, "${SLURM_ARRAY_TASK_ID}") << "\n";
  }
  {
    std::ofstream sh(dir + "/merge.sh");
    sh << "#!/bin/bash\n#SBATCH --job-name=skate-sweep-merge\nset -euo pipefail\n"
       << "exec " << MergeCommand(o) << "\n";
  }
  std::vector<std::string> common = {"/usr/bin/env", "sbatch", "--parsable"};
  if (!o.partition.empty()) common.push_back(Cat({"--partition=", o.partition}));
  std::string array = Cat({"--array=0-", std::to_string(o.shards - 1)});
  if (o.array_max > 0) array += Cat({"%", std::to_string(o.array_max)});
  std::vector<std::string> args = common;
  args.insert(args.end(), {array, "-o", dir + "/array_%A_%a.out", dir + "/array.sh"});
  std::string array_id, merge_id;
  if (Capture(args, dir + "/sbatch_array.txt", &array_id) != 0 || array_id.empty()) {
    std::fprintf(stderr, "skate sweep: sbatch of the array failed: %s\n",
                 ReadAll(dir + "/sbatch_array.txt.err").c_str());
    return 3;
  }
  array_id = array_id.substr(0, array_id.find(';'));  // "id;cluster" on a federation
  args = common;
  args.insert(args.end(), {Cat({"--dependency=afterok:", array_id}), "-o", dir + "/merge_%j.out",
                           dir + "/merge.sh"});
  if (Capture(args, dir + "/sbatch_merge.txt", &merge_id) != 0 || merge_id.empty()) {
    std::fprintf(stderr, "skate sweep: sbatch of the merge job failed: %s\n",
                 ReadAll(dir + "/sbatch_merge.txt.err").c_str());
    return 3;
  }
  merge_id = merge_id.substr(0, merge_id.find(';'));
  json j = {{"scheduler", "slurm"},
            {"array_job", array_id},
            {"merge_job", merge_id},
            {"array", array},
            {"shards", o.shards}};
  std::ofstream(dir + "/jobs.json") << j.dump(2) << "\n";
  std::printf("{\"array_job\": \"%s\", \"merge_job\": \"%s\", \"shards\": %d}\n", array_id.c_str(),
              merge_id.c_str(), o.shards);
  std::fprintf(stderr,
               "skate sweep: submitted array job %s (%d tasks) and merge job %s "
               "(afterok:%s); `skate sweep status %s`\n",
               array_id.c_str(), o.shards, merge_id.c_str(), array_id.c_str(), o.out.c_str());
  return 0;
}

int WriteKubernetes(const ClusterOptions& o, const std::string& image) {
  const std::string dir = o.out + "/k8s";
  fs::create_directories(dir);
  // Every pod mounts the same volume at the output folder (a ReadWriteMany claim).
  const json volume = {{"name", "sweep-output"},
                       {"persistentVolumeClaim", {{"claimName", "skate-sweep-output"}}}};
  const json mount = {{"name", "sweep-output"}, {"mountPath", o.out}};
  const json array_job = {
      {"apiVersion", "batch/v1"},
      {"kind", "Job"},
      {"metadata", {{"name", "skate-sweep"}}},
      {"spec",
       {{"completionMode", "Indexed"},
        {"completions", o.shards},
        {"parallelism", o.array_max > 0 ? o.array_max : o.shards},
        {"backoffLimit", 0},
        {"template",
         {{"spec",
           {{"restartPolicy", "Never"},
            {"volumes", {volume}},
            {"containers",
             {{{"name", "shard"},
               {"image", image},
               {"command", {"/bin/sh", "-c", ShardCommand(o, "${JOB_COMPLETION_INDEX}")}},
               {"resources", {{"requests", {{"cpu", std::to_string(o.jobs_per_shard)}}}}},
               {"volumeMounts", {mount}}}}}}}}}}}};
  // Kubernetes has no dependency between Jobs: the merge waits (bounded, 24 h) for every shard's
  // done-marker, then merges.
  const std::string wait =
      Cat({"for i in $(seq 0 ", std::to_string(o.shards - 1), "); do n=0; until [ -f \"", o.out,
           "/shards/$i/done.json\" ]; do n=$((n+1)); [ $n -lt 8640 ] || exit 1; sleep 10; done; "
           "done; exec ",
           MergeCommand(o)});
  const json merge_job = {{"apiVersion", "batch/v1"},
                          {"kind", "Job"},
                          {"metadata", {{"name", "skate-sweep-merge"}}},
                          {"spec",
                           {{"completions", 1},
                            {"backoffLimit", 0},
                            {"template",
                             {{"spec",
                               {{"restartPolicy", "Never"},
                                {"volumes", {volume}},
                                {"containers",
                                 {{{"name", "merge"},
                                   {"image", image},
                                   {"command", {"/bin/sh", "-c", wait}},
                                   {"volumeMounts", {mount}}}}}}}}}}}};
  const json list = {{"apiVersion", "v1"}, {"kind", "List"}, {"items", {array_job, merge_job}}};
  const std::string path = dir + "/sweep.json";
  std::ofstream(path) << list.dump(2) << "\n";
  std::printf("%s\n", path.c_str());
  std::fprintf(stderr, "skate sweep: wrote %s (kubectl apply -f %s)\n", path.c_str(), path.c_str());
  return 0;
}

int SweepStatus(const std::string& dir) {
  int shards = 0;
  json jobs;
  if (fs::exists(dir + "/slurm/jobs.json")) {
    std::ifstream in(dir + "/slurm/jobs.json");
    jobs = json::parse(in, nullptr, false);
    if (jobs.is_object()) shards = jobs.value("shards", 0);
  }
  int done = 0, present = 0;
  if (fs::exists(dir + "/shards")) {
    for (const auto& e : fs::directory_iterator(dir + "/shards")) {
      ++present;
      if (fs::exists(e.path() / "done.json")) ++done;
    }
  }
  if (shards == 0) shards = present;
  const bool merged = fs::exists(dir + "/summary.md") && fs::exists(dir + "/done.json");
  std::printf("shards done: %d/%d\nmerged: %s\n", done, shards, merged ? "yes" : "no");
  if (jobs.is_object() && jobs.contains("array_job")) {
    std::string live;
    const std::string ids =
        Cat({jobs["array_job"].get<std::string>(), ",", jobs["merge_job"].get<std::string>()});
    const int rc = Capture({"/usr/bin/env", "squeue", "-h", "-j", ids, "-o", "%i %j %T %M"},
                           dir + "/slurm/squeue.txt", &live);
    // Finished jobs leave squeue (no accounting: no sacct); the done-markers tell the rest.
    if (rc == 0) {
      std::printf("live jobs (squeue):\n%s\n", live.empty() ? "  none" : live.c_str());
    } else {
      std::printf("squeue: not available (exit %d)\n", rc);
    }
  }
  return merged ? 0 : 1;
}

}  // namespace skate::tools
