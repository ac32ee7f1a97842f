#pragma once
// `skate sweep` on a cluster: a Slurm job array (one task per shard) plus a dependent merge job,
// or a Kubernetes Indexed Job manifest plus a merge Job; `skate sweep status` (docs/cluster.md).

#include <string>

namespace skate::tools {

struct ClusterOptions {
  std::string spec;  // absolute
  std::string out;   // absolute; shards in out/shards/<i>, the merged report in out
  int shards{2};
  int jobs_per_shard{1};
  std::string partition;  // "" : the default one
  int array_max{0};       // at most this many array tasks at a time (0: no throttle)
  std::string skate;      // the skate executable the jobs run (absolute)
};

// Writes out/slurm/{array,merge}.sh, submits them (sbatch) and writes out/slurm/jobs.json;
// prints the job ids. Returns the exit code.
int SubmitSlurm(const ClusterOptions& options);
// Writes out/k8s/sweep.json: a List of an Indexed Job (a shard per index) and a merge Job.
int WriteKubernetes(const ClusterOptions& options, const std::string& image);
// Shards done (their done-markers) and, when submitted to Slurm, its live jobs (squeue).
int SweepStatus(const std::string& dir);

}  // namespace skate::tools
