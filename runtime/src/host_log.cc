#include "skate/runtime/host_log.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "skate/evaluation/log_schema.h"

namespace skate::runtime {
namespace {
constexpr std::size_t kFileBuffer = 1 << 20;  // bytes per log file
std::FILE* Open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot open log file '" + path + "' for writing");
  return f;
}
}  // namespace

HostLog::HostLog(const std::string& dir, const std::vector<std::string>& joints,
                 const std::vector<std::string>& legs)
    : ring_(new LogRecord[kCapacity]), directory_(dir) {
  namespace logs = evaluation::logs;
  std::filesystem::create_directories(dir);
  struct Opened {
    std::FILE** file;
    const logs::LogFile& schema;
  };
  for (const Opened& o :
       {Opened{&sensors_, logs::sensors::kLog}, Opened{&estimate_, logs::estimate::kLog},
        Opened{&plan_, logs::plan::kLog}, Opened{&commands_, logs::commands::kLog},
        Opened{&timing_, logs::timing::kLog}}) {
    *o.file = Open(dir + "/" + std::string(o.schema.file));
    std::setvbuf(*o.file, nullptr, _IOFBF, kFileBuffer);
    std::fputs(logs::Header(o.schema, joints, legs).c_str(), *o.file);
  }
  row_.reserve(4096);
  writer_ = std::thread([this] { Run(); });
}

HostLog::~HostLog() {
  try {
    Close();
  } catch (...) {  // the caller that cares calls Close() itself
  }
  for (std::FILE* f : {sensors_, estimate_, plan_, commands_, timing_}) {
    if (f) std::fclose(f);
  }
}

bool HostLog::Push(const LogRecord& record) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  const std::size_t next = (head + 1) % kCapacity;
  if (next == tail_.load(std::memory_order_acquire)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  ring_[head] = record;
  head_.store(next, std::memory_order_release);
  return true;
}

void HostLog::Close() {
  if (!writer_.joinable()) return;
  stop_.store(true);
  writer_.join();
  bool ok = true;
  for (std::FILE** f : {&sensors_, &estimate_, &plan_, &commands_, &timing_}) {
    ok = !std::ferror(*f) && ok;
    ok = std::fclose(*f) == 0 && ok;
    *f = nullptr;
  }
  if (!ok) throw std::runtime_error("writing the host logs in '" + directory_ + "' failed");
}

void HostLog::Run() {
  while (true) {
    const bool stopping = stop_.load();
    std::size_t tail = tail_.load(std::memory_order_relaxed);
    bool wrote = false;
    while (tail != head_.load(std::memory_order_acquire)) {
      Write(ring_[tail]);
      ++written_;
      wrote = true;
      tail = (tail + 1) % kCapacity;
      tail_.store(tail, std::memory_order_release);
    }
    // Whole rows only reach the files: the buffers (1 MiB, far more than a cycle's rows) are
    // written out once per cycle, so a process killed with SIGKILL leaves complete lines.
    if (wrote) {
      for (std::FILE* f : {sensors_, estimate_, plan_, commands_, timing_}) std::fflush(f);
    }
    if (stopping) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void HostLog::Write(const LogRecord& r) {
  using evaluation::logs::AppendInteger;
  using evaluation::logs::AppendNumber;
  const int n = r.num_joints, legs = r.num_legs;
  std::string& row = row_;
  auto begin_row = [&] {
    row.clear();
    row.append(std::to_string(r.step));
    AppendNumber(r.time, &row);
  };
  auto end_row = [&](std::FILE* f) {
    row.push_back('\n');
    std::fwrite(row.data(), 1, row.size(), f);
  };

  begin_row();
  for (const auto* a : {&r.q, &r.qd, &r.tau}) {
    for (int j = 0; j < n; ++j) AppendNumber((*a)[j], &row);
  }
  for (double v : r.imu_q) AppendNumber(v, &row);
  for (double v : r.imu_w) AppendNumber(v, &row);
  for (double v : r.imu_a) AppendNumber(v, &row);
  for (int i = 0; i < legs; ++i) {
    AppendInteger((r.wheel_encoders >> i) & 1u, &row);
    AppendNumber(r.wheel_angle[i], &row);
  }
  AppendInteger(static_cast<long long>(r.odometry_sequence), &row);
  AppendNumber(r.odometry_time, &row);
  for (double v : r.odometry_v) AppendNumber(v, &row);
  for (double v : r.odometry_cov) AppendNumber(v, &row);
  end_row(sensors_);

  begin_row();
  for (double v : r.p_est) AppendNumber(v, &row);
  for (double v : r.q_est) AppendNumber(v, &row);
  for (double v : r.v_est) AppendNumber(v, &row);
  for (double v : r.w_est) AppendNumber(v, &row);
  for (double v : r.terrain_n) AppendNumber(v, &row);
  AppendNumber(r.terrain_offset, &row);
  for (int i = 0; i < legs; ++i) AppendInteger(r.contact[i], &row);
  end_row(estimate_);

  begin_row();
  for (double v : r.p_ref_C) AppendNumber(v, &row);
  for (double v : r.v_ref_C) AppendNumber(v, &row);
  for (double v : r.q_ref_CB) AppendNumber(v, &row);
  for (int i = 0; i < legs; ++i) {
    AppendInteger(r.phase[i], &row);
    for (double v : r.p_BWi_C[i]) AppendNumber(v, &row);
  }
  AppendNumber(r.v_forward, &row);
  AppendNumber(r.v_lateral, &row);
  AppendNumber(r.yaw_rate, &row);
  AppendInteger(r.skate_mode, &row);
  end_row(plan_);

  begin_row();
  for (int j = 0; j < n; ++j) AppendInteger(r.mode[j], &row);
  for (int j = 0; j < n; ++j) AppendNumber(r.tau_ff[j], &row);
  for (int j = 0; j < n; ++j) AppendNumber(r.q_d[j], &row);
  end_row(commands_);
  std::fprintf(timing_, "%lld,%.9f\n", static_cast<long long>(r.step), r.compute_time);
}

}  // namespace skate::runtime
