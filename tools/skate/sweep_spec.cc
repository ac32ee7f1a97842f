#include "sweep_spec.h"

#include "sweep_variant.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

// SplitMix64 (Steele, Lea, Flood 2014): a fixed, platform-independent hash, so that a job's
// seed and a random sample are the same on every machine and standard library.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Attribute(const std::string& file, const tinyxml2::XMLElement* e, const char* name) {
  double v = 0.0;
  if (e->QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v)) {
    Fail(file, e->GetLineNum(),
         std::string("<") + e->Name() + "> expects a number in attribute '" + name + "'");
  }
  return v;
}

bool KnownParameter(const std::string& name) {
  if (IsVariantParameter(name)) return true;  // speed, yaw_rate, incline, PART/NAME
  for (const SweepParameterKind& k : SweepParameterKinds()) {
    if (name == k.name) return true;
  }
  return false;
}

// Rounds to 1e-9 so that a range's 0.1 steps print as written, not as 0.30000000000000004.
double Clean(double v) { return std::round(v * 1e9) / 1e9; }

std::vector<double> ValuesOf(const std::string& file, const tinyxml2::XMLElement* e) {
  const int line = e->GetLineNum();
  std::vector<double> values;
  if (const char* list = e->Attribute("values")) {
    std::istringstream in(list);
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) {
        Fail(file, line, "values=\"" + std::string(list) + "\": '" + word + "' is not a number");
      }
      values.push_back(v);
    }
    if (values.empty()) Fail(file, line, "values=\"\" holds no value");
  } else if (e->Attribute("from")) {
    const double from = Attribute(file, e, "from");
    const double to = Attribute(file, e, "to");
    const double step = Attribute(file, e, "step");
    if (step <= 0.0 || to < from) Fail(file, line, "a range expects from <= to and step > 0");
    const double n = std::floor((to - from) / step + 1e-9) + 1.0;
    if (n > 10000) Fail(file, line, "the range has more than 10000 values");
    for (int i = 0; i < static_cast<int>(n); ++i) values.push_back(Clean(from + i * step));
  } else if (e->Attribute("random")) {
    const int count = e->IntAttribute("random", 0);
    const double lo = Attribute(file, e, "min");
    const double hi = Attribute(file, e, "max");
    const auto seed = static_cast<std::uint64_t>(e->Int64Attribute("seed", 1));
    if (count < 1 || count > 10000 || hi < lo) {
      Fail(file, line, "a random sample expects random=\"1..10000\" and min <= max");
    }
    for (int i = 0; i < count; ++i) {
      const double u =
          static_cast<double>(SplitMix64(seed * 1000003ull + static_cast<std::uint64_t>(i)) >> 11) *
          0x1.0p-53;
      // Four decimals: the value the CSV shows is the value that ran.
      values.push_back(std::round((lo + (hi - lo) * u) * 1e4) / 1e4);
    }
  } else {
    Fail(file, line, "<parameter> expects values=\"...\", from/to/step or random/min/max/seed");
  }
  return values;
}

}  // namespace

const char* ToString(SweepLogLevel level) {
  switch (level) {
    case SweepLogLevel::kNone:
      return "none";
    case SweepLogLevel::kSummary:
      return "summary";
    case SweepLogLevel::kFull:
      return "full";
  }
  return "summary";
}

const std::vector<SweepParameterKind>& SweepParameterKinds() {
  static const std::vector<SweepParameterKind> kinds = {
      {"friction_scale", "every contact's friction coefficient x (skate run --friction-scale)"},
      {"link_mass_scale", "every body's mass x, unknown to the controller (--link-mass-scale)"},
      {"payload_mass",
       "kg on the torso, unknown to the controller (--payload M X Y Z) unless "
       "payload_declared is 1"},
      {"payload_x", "m, the payload's position in B"},
      {"payload_y", "m"},
      {"payload_z", "m"},
      {"payload_declared",
       "0 or 1: 1 declares the payload to the controller's model (a <payload> in the job's "
       "robot config copy, not --payload)"},
      {"initial_yaw", "degrees, the torso's heading at t = 0 (--initial-yaw)"},
      {"speed", "m/s, the forward speed of every command that moves (the job's scenario copy)"},
      {"yaw_rate", "rad/s, of every command that moves or turns (the job's scenario copy)"},
      {"incline", "degrees, the world's ground tilted uphill along the initial heading"},
      {"PART/NAME",
       "a plugin <param> of the robot config, PART estimator, planner, controller "
       "or skate (e.g. planner/swing_height)"},
  };
  return kinds;
}

std::size_t SweepSpec::JobCount() const {
  std::size_t n = static_cast<std::size_t>(seed_count);
  for (const SweepParameter& p : parameters) n *= p.values.size();
  return n;
}

SweepSpec LoadSweepSpec(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    Fail(path, doc.ErrorLineNum(), std::string("not a readable XML file: ") + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* root = doc.FirstChildElement("skate_sweep");
  if (!root) Fail(path, 1, "expected a <skate_sweep> root element");
  if (root->IntAttribute("format", 0) != 1) {
    Fail(path, root->GetLineNum(), "<skate_sweep> expects format=\"1\"");
  }
  SweepSpec spec;
  spec.file = fs::absolute(path).string();
  spec.name = root->Attribute("name") ? root->Attribute("name") : "";
  if (spec.name.empty()) Fail(path, root->GetLineNum(), "<skate_sweep> expects a name");
  const tinyxml2::XMLElement* scenario = root->FirstChildElement("scenario");
  if (!scenario || !scenario->Attribute("file")) {
    Fail(path, root->GetLineNum(), "expected <scenario file=\"...\"/>");
  }
  fs::path s = scenario->Attribute("file");
  if (s.is_relative()) s = fs::absolute(path).parent_path() / s;
  spec.scenario = s.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(spec.scenario, ec)) {
    Fail(path, scenario->GetLineNum(), "the scenario " + spec.scenario + " does not exist");
  }
  if (const tinyxml2::XMLElement* seeds = root->FirstChildElement("seeds")) {
    spec.seed_count = seeds->IntAttribute("count", 0);
    const long long base = seeds->Int64Attribute("base", 1);
    if (spec.seed_count < 1 || spec.seed_count > 1000 || base < 0) {
      Fail(path, seeds->GetLineNum(), "<seeds> expects count=\"1..1000\" and base >= 0");
    }
    spec.seed_base = static_cast<std::uint64_t>(base);
  }
  for (const tinyxml2::XMLElement* e = root->FirstChildElement("parameter"); e;
       e = e->NextSiblingElement("parameter")) {
    SweepParameter p;
    p.line = e->GetLineNum();
    p.name = e->Attribute("name") ? e->Attribute("name") : "";
    if (!KnownParameter(p.name)) {
      std::string known;
      for (const SweepParameterKind& k : SweepParameterKinds()) {
        known += (known.empty() ? "" : ", ") + std::string(k.name);
      }
      Fail(path, p.line, "unknown parameter '" + p.name + "' (expected one of " + known + ")");
    }
    for (const SweepParameter& q : spec.parameters) {
      if (q.name == p.name) Fail(path, p.line, "parameter '" + p.name + "' given twice");
    }
    p.values = ValuesOf(path, e);
    if (p.name == "payload_declared") {
      for (double v : p.values) {
        if (v != 0.0 && v != 1.0) {
          Fail(path, p.line,
               "parameter 'payload_declared': expected values 0 (unknown to the controller) or 1 "
               "(declared), got " +
                   FormatValue(v));
        }
      }
    }
    spec.parameters.push_back(p);
  }
  if (spec.parameters.empty()) Fail(path, root->GetLineNum(), "expected at least one <parameter>");
  if (const tinyxml2::XMLElement* map = root->FirstChildElement("map")) {
    spec.map_x = map->Attribute("x") ? map->Attribute("x") : "";
    spec.map_y = map->Attribute("y") ? map->Attribute("y") : "";
    auto varied = [&](const std::string& name) {
      for (const SweepParameter& p : spec.parameters) {
        if (p.name == name) return true;
      }
      return false;
    };
    if (!varied(spec.map_x) || !varied(spec.map_y) || spec.map_x == spec.map_y) {
      Fail(path, map->GetLineNum(), "<map> expects x and y: two different swept parameters");
    }
  }
  if (const tinyxml2::XMLElement* log = root->FirstChildElement("log")) {
    const std::string level = log->Attribute("level") ? log->Attribute("level") : "";
    if (level == "none") {
      spec.log_level = SweepLogLevel::kNone;
    } else if (level == "summary") {
      spec.log_level = SweepLogLevel::kSummary;
    } else if (level == "full") {
      spec.log_level = SweepLogLevel::kFull;
    } else {
      Fail(path, log->GetLineNum(), "<log> expects level=\"none\", \"summary\" or \"full\"");
    }
  }
  if (spec.JobCount() > 1000000) Fail(path, root->GetLineNum(), "more than 10^6 jobs");
  return spec;
}

SweepJob JobOf(const SweepSpec& spec, std::size_t k) {
  SweepJob job;
  job.index = k;
  std::size_t rest = k / static_cast<std::size_t>(spec.seed_count);
  job.values.resize(spec.parameters.size());
  // The last parameter varies fastest (after the seeds).
  for (std::size_t i = spec.parameters.size(); i-- > 0;) {
    const std::size_t n = spec.parameters[i].values.size();
    job.values[i] = spec.parameters[i].values[rest % n];
    rest /= n;
  }
  job.seed = static_cast<long long>(
      SplitMix64(spec.seed_base * 0x100000001B3ull + static_cast<std::uint64_t>(k)) & 0x7fffffff);
  return job;
}

std::string FormatValue(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v == 0.0 ? 0.0 : v);
  return text;
}

JobPayload PayloadOf(const SweepSpec& spec, const SweepJob& job) {
  JobPayload out;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const std::string& name = spec.parameters[i].name;
    const double v = job.values[i];
    if (name == "payload_mass") out.mass = v;
    if (name == "payload_x") out.p_BP_B[0] = v;
    if (name == "payload_y") out.p_BP_B[1] = v;
    if (name == "payload_z") out.p_BP_B[2] = v;
    if (name == "payload_declared") out.declared = v == 1.0;
  }
  return out;
}

std::vector<std::string> RunOptionsOf(const SweepSpec& spec, const SweepJob& job) {
  std::vector<std::string> out = {"--seed", std::to_string(job.seed)};
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const std::string& name = spec.parameters[i].name;
    const std::string value = FormatValue(job.values[i]);
    if (name == "friction_scale") {
      out.insert(out.end(), {"--friction-scale", value});
    } else if (name == "link_mass_scale") {
      out.insert(out.end(), {"--link-mass-scale", value});
    } else if (name == "initial_yaw") {
      out.insert(out.end(), {"--initial-yaw", value});
    }
  }
  const JobPayload payload = PayloadOf(spec, job);
  if (payload.mass > 0.0 && !payload.declared) {
    out.push_back("--payload");
    out.push_back(FormatValue(payload.mass));
    for (double v : payload.p_BP_B) out.push_back(FormatValue(v));
  }
  return out;
}

}  // namespace skate::tools
