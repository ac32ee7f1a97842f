#include "sweep_variant.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/robot_setup.h"

namespace skate::tools {
namespace {

namespace fs = std::filesystem;

constexpr const char* kParts[] = {"estimator", "planner", "controller", "skate"};

[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

void Load(const std::string& path, tinyxml2::XMLDocument* doc) {
  if (doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    Fail(path, doc->ErrorLineNum(), std::string("not a readable XML file: ") + doc->ErrorStr());
  }
}

void Save(const std::string& path, tinyxml2::XMLDocument* doc) {
  if (doc->SaveFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ": cannot write the job's copy");
  }
}

// Every `file` and `config` attribute of the document made absolute against `dir` (the folder
// of the file it was read from): the copy lives in the job's folder.
void AbsolutePaths(tinyxml2::XMLElement* e, const fs::path& dir) {
  for (; e; e = e->NextSiblingElement()) {
    for (const char* name : {"file", "config"}) {
      const char* value = e->Attribute(name);
      if (value && fs::path(value).is_relative()) {
        e->SetAttribute(name, (dir / value).lexically_normal().string().c_str());
      }
    }
    AbsolutePaths(e->FirstChildElement(), dir);
  }
}

bool Moves(const char* mode) {
  const std::string m = mode ? mode : "";
  return m == "skate_forward" || m == "skate_backward" || m == "walk";
}

// A base file into `doc` once (its paths made absolute); later edits of the job reuse it.
void LoadCopy(const std::string& path, bool* loaded, tinyxml2::XMLDocument* doc) {
  if (*loaded) return;
  Load(path, doc);
  if (doc->RootElement()) AbsolutePaths(doc->RootElement(), fs::path(path).parent_path());
  *loaded = true;
}

}  // namespace

bool IsVariantParameter(const std::string& name) {
  if (name == "speed" || name == "yaw_rate" || name == "incline" || name == "payload_declared") {
    return true;
  }
  const size_t slash = name.find('/');
  if (slash == std::string::npos || slash + 1 >= name.size()) return false;
  const std::string part = name.substr(0, slash);
  for (const char* p : kParts) {
    if (part == p) return name.find('/', slash + 1) == std::string::npos;
  }
  return false;
}

std::string WriteJobScenario(const SweepSpec& spec, const SweepJob& job,
                             const std::string& job_dir) {
  bool any = false;
  for (const SweepParameter& p : spec.parameters) any = any || IsVariantParameter(p.name);
  if (!any) return spec.scenario;

  const fs::path scenario_dir = fs::path(spec.scenario).parent_path();
  tinyxml2::XMLDocument scenario;
  Load(spec.scenario, &scenario);
  tinyxml2::XMLElement* root = scenario.RootElement();
  if (!root) Fail(spec.scenario, 1, "no root element");
  AbsolutePaths(root, scenario_dir);
  tinyxml2::XMLElement* robot = root->FirstChildElement("robot");
  tinyxml2::XMLElement* world = root->FirstChildElement("world");
  if (!robot || !robot->Attribute("config") || !world || !world->Attribute("file")) {
    Fail(spec.scenario, root->GetLineNum(),
         "a sweep that edits the scenario needs its <robot config> and <world file>");
  }
  double initial_yaw = 0.0;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (spec.parameters[i].name == "initial_yaw") initial_yaw = job.values[i];
  }
  const JobPayload payload = PayloadOf(spec, job);

  tinyxml2::XMLDocument robot_doc, world_doc;
  bool robot_edited = false, world_edited = false;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const std::string& name = spec.parameters[i].name;
    const double value = job.values[i];
    if (!IsVariantParameter(name)) continue;
    if (name == "speed" || name == "yaw_rate") {
      tinyxml2::XMLElement* commands = root->FirstChildElement("commands");
      int edited = 0;
      for (tinyxml2::XMLElement* at = commands ? commands->FirstChildElement("at") : nullptr; at;
           at = at->NextSiblingElement("at")) {
        const char* mode = at->Attribute("mode");
        if (name == "speed" && Moves(mode)) {
          const double sign =
              std::string(mode) == "skate_backward" ||
                      (std::string(mode) == "walk" && at->DoubleAttribute("forward", 1.0) < 0.0)
                  ? -1.0
                  : 1.0;
          at->SetAttribute("forward", FormatValue(sign * std::abs(value)).c_str());
          ++edited;
        } else if (name == "yaw_rate" &&
                   (Moves(mode) || at->DoubleAttribute("yaw_rate", 0.0) != 0.0)) {
          at->SetAttribute("yaw_rate", FormatValue(value).c_str());
          ++edited;
        }
      }
      if (edited == 0) {
        Fail(spec.scenario, commands ? commands->GetLineNum() : root->GetLineNum(),
             "the sweep varies " + name + ", but no command of the scenario moves" +
                 (name == "yaw_rate" ? " or turns" : ""));
      }
    } else if (name == "payload_declared") {
      const std::string robot_file = robot->Attribute("config");
      LoadCopy(robot_file, &robot_edited, &robot_doc);
      tinyxml2::XMLElement* r = robot_doc.RootElement();
      if (!r) Fail(robot_file, 1, "no root element");
      if (payload.declared && payload.mass > 0.0) {
        if (const tinyxml2::XMLElement* had = r->FirstChildElement("payload")) {
          Fail(robot_file, had->GetLineNum(),
               "the sweep declares its payload, but the robot config declares one already");
        }
        tinyxml2::XMLElement* p = r->InsertNewChildElement("payload");
        const double* xyz = payload.p_BP_B;
        p->SetAttribute("mass", FormatValue(payload.mass).c_str());
        p->SetAttribute(
            "xyz",
            (FormatValue(xyz[0]) + " " + FormatValue(xyz[1]) + " " + FormatValue(xyz[2])).c_str());
      }
    } else if (name == "incline") {
      const std::string world_file = world->Attribute("file");
      LoadCopy(world_file, &world_edited, &world_doc);
      tinyxml2::XMLElement* w = world_doc.RootElement();
      tinyxml2::XMLElement* ground = w ? w->FirstChildElement("ground") : nullptr;
      if (!ground) {
        Fail(world_file, w ? w->GetLineNum() : 1,
             "the sweep varies incline: the world needs a flat <ground> to tilt");
      }
      // The same plane through the same height, tilted to rise along the initial heading.
      ground->SetName("incline");
      ground->SetAttribute("angle_deg", FormatValue(value).c_str());
      ground->SetAttribute("heading_deg", FormatValue(initial_yaw).c_str());
    } else {
      const size_t slash = name.find('/');
      const std::string part = name.substr(0, slash), param = name.substr(slash + 1);
      const std::string robot_file = robot->Attribute("config");
      LoadCopy(robot_file, &robot_edited, &robot_doc);
      tinyxml2::XMLElement* r = robot_doc.RootElement();
      tinyxml2::XMLElement* element = r ? r->FirstChildElement(part.c_str()) : nullptr;
      if (!element) {
        Fail(robot_file, r ? r->GetLineNum() : 1,
             "the sweep varies " + name + ", but the robot config has no <" + part + ">");
      }
      tinyxml2::XMLElement* found = nullptr;
      for (tinyxml2::XMLElement* q = element->FirstChildElement("param"); q;
           q = q->NextSiblingElement("param")) {
        if (q->Attribute("name") && param == q->Attribute("name")) found = q;
      }
      if (!found) {
        found = element->InsertNewChildElement("param");
        found->SetAttribute("name", param.c_str());
      }
      found->SetAttribute("value", FormatValue(value).c_str());
    }
  }
  fs::create_directories(job_dir);
  if (robot_edited) {
    const std::string path = job_dir + "/robot.xml";
    Save(path, &robot_doc);
    robot->SetAttribute("config", path.c_str());
  }
  if (world_edited) {
    const std::string path = job_dir + "/world.xml";
    Save(path, &world_doc);
    world->SetAttribute("file", path.c_str());
  }
  const std::string path = job_dir + "/scenario.xml";
  Save(path, &scenario);
  return path;
}

void CheckJobConfigures(const SweepSpec& spec, const SweepJob& job, const std::string& dir) {
  bool params = false;
  for (const SweepParameter& p : spec.parameters) {
    params = params || (IsVariantParameter(p.name) && p.name.find('/') != std::string::npos);
  }
  if (!params) return;
  const ScenarioConfig scenario = LoadScenario(WriteJobScenario(spec, job, dir));
  try {
    PluginLoader loader;
    ConfigureRobot(LoadRobotConfig(scenario.robot_config), loader, RobotParts::kAll);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    for (const SweepParameter& p : spec.parameters) {
      const size_t slash = p.name.find('/');
      if (slash == std::string::npos) continue;
      const std::string param = p.name.substr(slash + 1);
      if (what.find("'" + param + "'") != std::string::npos ||
          what.find("\"" + param + "\"") != std::string::npos ||
          what.find("<param name=\"" + param) != std::string::npos) {
        Fail(spec.file, p.line, p.name + ": " + what);
      }
    }
    throw;
  }
}

}  // namespace skate::tools
