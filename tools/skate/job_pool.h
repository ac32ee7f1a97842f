#pragma once
// A pool of child processes (`skate regress`'s runs, `skate sweep`'s jobs): at most `parallel`
// at a time, each reported when it ends, with the pace so far as an ETA.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "child_process.h"

namespace skate::tools {

struct PoolJob {
  std::vector<std::string> args;  // args[0]: the program
  SpawnOptions io;
};

struct PoolJobDone {
  std::size_t index{0};  // of the job, 0..count-1
  int exit_code{0};      // -signal when killed by one
  double wall{0.0};      // s, from its start to its end
  std::size_t finished{0}, total{0}, running{0};
  double eta{0.0};  // s: the jobs left at the pace so far
};

// Starts job 0, 1, ... (make(k) builds job k just before it starts), `parallel` at a time, and
// calls on_done as each ends (in the order they end). Throws std::runtime_error when a job
// cannot be started (the running ones are killed first).
void RunJobPool(std::size_t count, int parallel, const std::function<PoolJob(std::size_t)>& make,
                const std::function<void(const PoolJobDone&)>& on_done);

}  // namespace skate::tools
