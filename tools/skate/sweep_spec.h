#pragma once
// A sweep specification (`skate sweep SPEC.xml`, format 1): a base scenario, the parameters to
// vary (each a list, a range with a step, or a seeded random sample), seeds per combination, the
// two parameters of the robustness maps and the log level of the runs:
//
//   <skate_sweep name="friction_payload" format="1">
//     <scenario file="short_skate.xml"/>                 relative to this file
//     <seeds count="2" base="1"/>                        replicates of every combination
//     <parameter name="friction_scale" values="0.6 0.8 1.0"/>
//     <parameter name="payload_mass" from="0" to="5" step="2.5"/>
//     <parameter name="initial_yaw" random="4" min="-10" max="10" seed="3"/>
//     <parameter name="payload_x" values="0.05"/>        a single value: a fixed condition
//     <map x="friction_scale" y="payload_mass"/>
//     <log level="summary"/>                             none | summary | full
//   </skate_sweep>
//
// The job list is the cartesian product of the parameters (the first one varies slowest) times
// the seeds; job k's seed is a hash of the spec's base seed and k, never of a shard.

#include <cstdint>
#include <string>
#include <vector>

namespace skate::tools {

enum class SweepLogLevel { kNone, kSummary, kFull };
const char* ToString(SweepLogLevel level);

// The parameters a sweep can vary and how `skate run` receives them.
struct SweepParameterKind {
  const char* name;
  const char* help;
};
const std::vector<SweepParameterKind>& SweepParameterKinds();

struct SweepParameter {
  std::string name;
  std::vector<double> values;
  int line{0};
};

struct SweepSpec {
  std::string file;
  std::string name;
  std::string scenario;  // absolute
  int seed_count{1};
  std::uint64_t seed_base{1};
  std::vector<SweepParameter> parameters;
  std::string map_x, map_y;  // parameter names ("" when the sweep has no map)
  SweepLogLevel log_level{SweepLogLevel::kSummary};

  std::size_t JobCount() const;
};

// Throws std::runtime_error "FILE:LINE: what was expected" on bad input.
SweepSpec LoadSweepSpec(const std::string& path);

struct SweepJob {
  std::size_t index{0};
  std::vector<double> values;  // one per SweepSpec::parameters
  long long seed{0};
};
// Job k of the spec (k < JobCount()).
SweepJob JobOf(const SweepSpec& spec, std::size_t k);

// How a value is written in the CSV and on `skate run`'s command line (the same text: the CSV
// holds what ran).
std::string FormatValue(double v);

// A job's payload: payload_mass (kg) at payload_x/y/z (m, in B), and whether payload_declared
// gives it to the controller's model (sweep_variant.h) instead of `skate run --payload`.
struct JobPayload {
  double mass{0.0};
  double p_BP_B[3]{0.0, 0.0, 0.0};
  bool declared{false};
};
JobPayload PayloadOf(const SweepSpec& spec, const SweepJob& job);

// The `skate run` options of a job (--seed, --friction-scale, --payload, --initial-yaw, ...).
std::vector<std::string> RunOptionsOf(const SweepSpec& spec, const SweepJob& job);

}  // namespace skate::tools
