#include "smp/ur/robot_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "smp/config/field_reader.h"
#include "smp/config/yaml_text.h"

namespace smp::ur {
namespace {

using config::MapEntry;
using config::ValueReader;

// The file's top-level fields, read straight into the robot's configuration.
const std::array<ParamSpec<UrRobotConfig>, 2>& header_fields() {
  static const std::array<ParamSpec<UrRobotConfig>, 2> t{
      text("name", &UrRobotConfig::name, "a name for reports"),
      choice<&UrRobotConfig::model>("model",
                                    "the arm: ur3e, ur5e, ur10e or ur16e (its joint limits)"),
  };
  return t;
}

}  // namespace

const std::vector<config::Section<UrRobotConfig>>& robot_file_sections() {
  using R = UrRobotConfig;
  using config::section;
  static const std::vector<config::Section<R>> sections{
      section("connection", "the controller's address and the ports", &R::connection,
              connection_fields()),
      section("tool", "the TCP and payload installed on the controller", &R::tool, tool_fields()),
      section("task", "where the task frame (the fixture) is in the robot's base", &R::task,
              task_fields()),
      section("limits", "the driver's limits on the commanded TCP velocity", &R::limits,
              motion_limit_fields()),
      section("link", "the F/T source and the checks of the link to the controller", &R::link,
              link_fields()),
      section("netft", "an ATI Net F/T at the flange (link.wrench_source: netft)", &R::netft,
              netft_fields()),
      section("supervisor", "the robot's safety envelope (smp::Supervisor)", &R::supervisor,
              supervisor_limit_fields()),
  };
  return sections;
}

std::vector<ParamInfo> robot_file_header_fields() { return config::field_infos(header_fields()); }

RobotLoad load_robot_text(const std::string& text, const std::string& file) {
  RobotLoad out;
  Diagnostics& d = out.diagnostics;
  const auto root = config::parse_yaml(text, file, d, "a robot file");
  if (!root) return out;
  ValueReader r(file, d);
  UrRobotConfig robot;
  config::FieldSources sources;
  const auto& sections = robot_file_sections();
  config::FieldReadOptions top;
  top.what = "robot file";
  top.sources = &sources;
  for (const auto& s : sections) top.other_keys.emplace_back(s.name);
  bool has_connection = false;
  top.other = [&](const MapEntry& e) {
    const auto s = std::find_if(sections.begin(), sections.end(),
                                [&](const auto& x) { return x.name == e.key; });
    config::FieldReadOptions o;
    o.prefix = e.key;
    o.sources = &sources;
    if (e.key == "connection") {
      has_connection = true;
      const auto missing =
          config::read_fields(r, e.value, connection_fields(), robot.connection, o);
      for (const auto name : missing)
        r.error(e.value, fmt::format("connection.{} is required: the controller's address", name));
      return;
    }
    s->read(r, e.value, robot, o);
  };
  config::read_fields(r, *root, header_fields(), robot, top);
  if (d.has_errors()) return out;
  if (!has_connection) {
    d.error(Location{file, 1, 1},
            "the robot file has no 'connection:' section: it needs connection.host, the "
            "controller's address");
    return out;
  }
  for (const config::FieldProblem& p : limit_rule_problems(robot.supervisor))
    d.error(sources.where(p.field, Location{file, 1, 1}), p.message);
  const UrMotionLimits& l = robot.limits;
  if (l.max_speed > robot.supervisor.max_linear_velocity)
    d.error(sources.where("limits.max_speed", Location{file, 1, 1}),
            fmt::format(
                "limits.max_speed = {} m/s is above supervisor.max_linear_velocity = {} m/s: the "
                "supervisor would never let it through",
                l.max_speed, robot.supervisor.max_linear_velocity));
  if (robot.link.wrench_source == WrenchSource::kNetFt && robot.netft.host.empty())
    d.error(sources.where("link.wrench_source", Location{file, 1, 1}),
            "link.wrench_source is netft: the netft: section needs host, the sensor's address");
  if (d.has_errors()) return out;
  out.robot = robot;
  return out;
}

RobotLoad load_robot_file(const std::string& path, files::FileSnapshot* snapshot) {
  RobotLoad r;
  const auto text = config::read_config_file(path, r.diagnostics, "a robot file", snapshot);
  return text ? load_robot_text(*text, path) : r;
}

}  // namespace smp::ur
