#include "job_pool.h"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace skate::tools {

void RunJobPool(std::size_t count, int parallel, const std::function<PoolJob(std::size_t)>& make,
                const std::function<void(const PoolJobDone&)>& on_done) {
  using Clock = std::chrono::steady_clock;
  struct Running {
    std::size_t index;
    pid_t pid;
    Clock::time_point start;
  };
  const auto t0 = Clock::now();
  const std::size_t slots = static_cast<std::size_t>(parallel > 0 ? parallel : 1);
  std::vector<Running> running;
  std::size_t next = 0, finished = 0;
  while (next < count || !running.empty()) {
    while (next < count && running.size() < slots) {
      const std::size_t k = next++;
      try {
        const PoolJob job = make(k);
        running.push_back({k, Spawn(job.args, job.io), Clock::now()});
      } catch (const std::exception&) {
        for (const Running& r : running) {
          kill(r.pid, SIGKILL);
          waitpid(r.pid, nullptr, 0);
        }
        throw;
      }
    }
    for (std::size_t i = 0; i < running.size();) {
      int exit_code = 0;
      if (!Reap(running[i].pid, &exit_code)) {
        ++i;
        continue;
      }
      const Running r = running[i];
      running.erase(running.begin() + static_cast<long>(i));
      ++finished;
      PoolJobDone done;
      done.index = r.index;
      done.exit_code = exit_code;
      done.wall = std::chrono::duration<double>(Clock::now() - r.start).count();
      done.finished = finished;
      done.total = count;
      done.running = running.size();
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      done.eta = static_cast<double>(count - finished) * elapsed / static_cast<double>(finished);
      on_done(done);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace skate::tools
