#include "smp/sim/world_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>

#include "smp/config/field_reader.h"
#include "smp/config/yaml_text.h"
#include "smp/sim/arm_model.h"
#include "smp/sim/arm_servo.h"
#include "smp/sim/world_plausibility.h"
#include "smp/skill/overrides.h"
#include "smp/trace/trace_header.h"

namespace smp::sim {
namespace {

using config::MapEntry;
using config::ValueReader;

// The world file's own keys, beside its sections.
struct WorldHeader {
  std::string world;
  std::uint64_t seed = WorldConfig{}.seed;
  RobotKind robot = WorldConfig{}.robot;
};

const std::array<ParamSpec<WorldHeader>, 3>& header_fields() {
  static const std::array<ParamSpec<WorldHeader>, 3> t{
      text("world", &WorldHeader::world, "a name for reports"),
      uint64("seed", &WorldHeader::seed,
             "seeds every random stream of the cell (today: the sensor's noise and drift)"),
      choice<&WorldHeader::robot>(
          "robot",
          "what moves the tool: cartesian_servo (an ideal velocity servo, section "
          "servo:), puma560 (the PUMA 560 arm, sections servo: and arm:) or ur5e (the "
          "Universal Robots UR5e arm, sections servo: and arm:, whose defaults it sets)"),
  };
  return t;
}

// The part kind whose section `key` is, if it is one.
std::optional<geometry::PartKind> kind_of_section(const std::string& key) {
  const auto& names = ChoiceNames<geometry::PartKind>::names;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == key) return static_cast<geometry::PartKind>(i);
  return std::nullopt;
}

std::string choice_name(geometry::PartKind k) {
  return std::string(ChoiceNames<geometry::PartKind>::names[static_cast<std::size_t>(k)]);
}

// The message for a world file of before the part kinds: what to write instead of its
// `connector:` section.
std::string connector_section_moved(const YAML::Node& old) {
  static const std::map<std::string, std::string> moved{
      {"clearance", "dsub.clearance"},
      {"engagement_depth", "dsub.depth"},
      {"pin_force_per_contact", "dsub.pin_force_per_contact"},
      {"pin_engagement_length", "dsub.pin_engagement_length"},
      {"pin_friction_stiffness", "dsub.pin_friction_stiffness"},
      {"plug_mass", "part.mass"},
      {"friction", "part.friction"},
      {"wall_thickness", "part.wall_thickness"},
      {"base_thickness", "part.base_thickness"}};
  std::string part = "part:\n  kind: dsub\n", dsub = "dsub:\n";
  if (old.IsMap()) {
    for (const auto& kv : old) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const std::string value = kv.second.IsScalar() ? kv.second.Scalar() : "...";
      if (key == "type") {
        dsub += fmt::format("  shell: {}\n", value == "db25" ? "B" : "E");
        continue;
      }
      const auto it = moved.find(key);
      if (it == moved.end()) continue;
      const std::string field = it->second.substr(it->second.find('.') + 1);
      (it->second.starts_with("part.") ? part : dsub) += fmt::format("  {}: {}\n", field, value);
    }
  }
  return fmt::format(
      "'connector:' is now two sections, 'part:' (what every part kind has) and "
      "'dsub:' (the D-sub's own fields; type de9 is shell E, db25 shell B, "
      "engagement_depth is depth, plug_mass is part.mass). Write instead:\n{}{}",
      part, dsub);
}

// Empty when the override's SECTION.FIELD[.x|y|z] names a world field; else what is wrong, with
// did-you-mean, so that the error is at the --set (not at a key the override made in the file).
std::string unknown_override_field(const std::string& dotted) {
  const auto dot = dotted.find('.');
  const std::string section = dotted.substr(0, dot);
  const std::string rest = dotted.substr(dot + 1);
  const std::string field = rest.substr(0, rest.find('.'));
  const auto& sections = world_sections();
  std::vector<std::string> names;
  for (const auto& s : sections) names.emplace_back(s.name);
  const auto s = std::find_if(sections.begin(), sections.end(),
                              [&](const auto& x) { return x.name == section; });
  if (s == sections.end())
    return fmt::format("'{}': the world has no section '{}'{}", dotted, section,
                       did_you_mean(section, names));
  std::vector<std::string> fields;
  for (const ParamInfo& f : s->fields) fields.emplace_back(f.name);
  if (section == "sensor") fields.emplace_back("model");
  if (std::find(fields.begin(), fields.end(), field) == fields.end())
    return fmt::format("'{}': section '{}' has no field '{}'{}", dotted, section, field,
                       did_you_mean(field, fields));
  return {};
}

// The part's MJCF files: a relative path the world file writes is from the file's folder; one a
// --set gives, from the working directory (as any path on the command line).
void resolve_part_files(geometry::MjcfPartConfig& c, const std::string& world_file,
                        const config::FieldSources& sources) {
  const std::filesystem::path folder = std::filesystem::path(world_file).parent_path();
  for (const auto& [field, path] :
       {std::pair{"mjcf.file", &c.file}, std::pair{"mjcf.fixture_file", &c.fixture_file}}) {
    if (path->empty() || std::filesystem::path(*path).is_absolute() || sources.override_of(field))
      continue;
    *path = (folder / *path).lexically_normal().string();
  }
}

}  // namespace

std::vector<ParamInfo> world_header_fields() { return config::field_infos(header_fields()); }

WorldLoad load_world_text(const std::string& text, const std::string& file,
                          const std::vector<skill::Override>& overrides) {
  WorldLoad out;
  Diagnostics& d = out.diagnostics;
  auto root = config::parse_yaml(text, file, d, "a world file");
  if (!root) return out;
  ValueReader r(file, d);
  WorldConfig w;
  // Overrides replace nodes by dotted name before anything is read; the fields they set are
  // read by a reader of their own, whose messages are at the --set.
  config::FieldSources sources;
  std::deque<ValueReader> override_readers;
  for (const skill::Override& o : overrides) {
    const auto dot = o.name.find('.');
    const std::string origin = fmt::format("--set {}={}", o.name, o.value);
    if (dot == std::string::npos || !root->IsMap()) {
      d.error(
          {origin, 0, 0},
          fmt::format("world field '{}' should be SECTION.FIELD, e.g. 'dsub.clearance'", o.name));
      continue;
    }
    if (const std::string unknown = unknown_override_field(o.name); !unknown.empty()) {
      d.error({origin, 0, 0}, unknown);
      continue;
    }
    try {
      YAML::Node value = YAML::Load(o.value);
      const std::string section = o.name.substr(0, dot);
      std::string field = o.name.substr(dot + 1);
      if (!(*root)[section].IsDefined() || (*root)[section].IsNull())
        (*root)[section] = YAML::Node(YAML::NodeType::Map);
      YAML::Node fields_node = (*root)[section];
      const auto dot2 = field.find('.');
      if (dot2 == std::string::npos) {
        fields_node[field] = value;
      } else {  // one component of a 3-vector: SECTION.FIELD.x|y|z
        const std::string component = field.substr(dot2 + 1);
        field.resize(dot2);
        const int i = component == "x" ? 0 : component == "y" ? 1 : component == "z" ? 2 : -1;
        if (i < 0) {
          d.error({origin, 0, 0},
                  fmt::format("'{}': a component of a 3-vector field is .x, .y or .z", o.name));
          continue;
        }
        YAML::Node target = fields_node[field];
        if (target.IsSequence() && target.size() == 3)
          target[static_cast<std::size_t>(i)] = value;
        else if (target.IsMap())
          target[component] = value;
        else if (!target.IsDefined() || target.IsNull())
          fields_node[field][component] = value;
        else {
          d.error({origin, 0, 0},
                  fmt::format("'{}': {}.{} is not a 3-vector", o.name, section, field));
          continue;
        }
      }
      override_readers.emplace_back(origin, d, false);
      sources.override_with(section + "." + field, override_readers.back());
    } catch (const YAML::Exception& e) {
      d.error({origin, 0, 0}, fmt::format("the value '{}' is not valid YAML ({})", o.value, e.msg));
    }
  }

  WorldHeader header;
  const auto& sections = world_sections();
  config::FieldReadOptions top;
  top.what = "world file";
  top.sources = &sources;
  for (const auto& s : sections) top.other_keys.emplace_back(s.name);
  top.other_keys.emplace_back("connector");
  std::map<std::string, Location> given;  // the sections the file writes, at their keys
  top.other = [&](const MapEntry& e) {
    if (e.key == "connector") {
      r.error(e.key_node, connector_section_moved(e.value));
      return;
    }
    given[e.key] = r.loc(e.key_node);
    const auto s = std::find_if(sections.begin(), sections.end(),
                                [&](const auto& x) { return x.name == e.key; });
    config::FieldReadOptions o;
    o.prefix = e.key;
    o.sources = &sources;
    if (e.key == "sensor") {  // a preset first, that the section's other keys adjust
      o.other_keys = {"model"};
      if (e.value.IsMap() && e.value["model"]) {
        const YAML::Node model = e.value["model"];
        const std::string m = model.IsScalar() ? model.Scalar() : "";
        if (m == "lord_15_50")
          w.sensor = SensorConfig::lord_15_50_class();
        else if (m == "ur_eseries")
          w.sensor = SensorConfig::ur_eseries();
        else if (m != "ideal")
          r.error(model,
                  fmt::format("sensor.model: expected 'ideal', 'lord_15_50' or 'ur_eseries'{}",
                              did_you_mean(m, {"ideal", "lord_15_50", "ur_eseries"})));
      }
    }
    s->read(r, e.value, w, o);
  };
  // robot: ur5e first sets the arm section to the UR5e's defaults, which its keys then adjust
  // (the header's own reader reports a robot that is not one of the choices).
  if (root->IsMap()) {
    const YAML::Node robot = static_cast<const YAML::Node&>(*root)["robot"];  // adds no key
    if (robot && robot.IsScalar() &&
        robot.Scalar() == ChoiceNames<RobotKind>::names[static_cast<std::size_t>(RobotKind::kUr5e)])
      w.arm = ArmConfig::ur5e();
  }
  config::read_fields(r, *root, header_fields(), header, top);
  if (d.has_errors()) return out;
  for (const auto& [key, where] : given) {
    const auto kind = kind_of_section(key);
    if (kind && *kind != w.part.kind)
      d.error(where, fmt::format("'{}:' describes a {} part, but part.kind is {}: remove it or "
                                 "set part.kind: {}",
                                 key, key, choice_name(w.part.kind), key));
  }
  if (const auto arm = given.find("arm"); arm != given.end() && !has_arm(header.robot)) {
    d.error(arm->second,
            "'arm:' describes an arm (robot: puma560 or ur5e), but robot is cartesian_servo: "
            "remove it or set robot: puma560 or robot: ur5e");
  }
  if (d.has_errors()) return out;
  w.robot = header.robot;
  resolve_part_files(w.mjcf, file, sources);
  for (const config::FieldProblem& p : world_rule_problems(w)) {
    d.error(sources.where(p.field, Location{file, 0, 0}), p.message);
  }
  if (d.has_errors()) return out;
  // The arm must reach the start pose from its base: found here, at the base, not when the
  // cell is built.
  if (has_arm(w.robot)) {
    try {
      arm_start(w, make_layout(w));
    } catch (const std::invalid_argument& e) {
      d.error(sources.where("arm.base_position", Location{file, 0, 0}), e.what());
      return out;
    }
  }
  w.seed = header.seed;
  for (const config::FieldProblem& p : world_plausibility_problems(w))
    d.warning(sources.where(p.field, Location{file, 0, 0}), p.message);
  out.name = header.world;
  out.world = w;
  return out;
}

WorldLoad load_world_file(const std::string& path, const std::vector<skill::Override>& overrides,
                          files::FileSnapshot* snapshot) {
  WorldLoad r;
  const auto text = config::read_config_file(path, r.diagnostics, "a world file", snapshot);
  return text ? load_world_text(*text, path, overrides) : r;
}

WorldLoad world_of_trace(const Trace& trace) {
  const std::vector<std::string> lines = header_values(trace.header, "world-file");
  if (lines.empty()) {
    WorldLoad none;
    none.diagnostics.error({trace.path, 0, 0},
                           "the trace stores no world file (`# world-file:` lines): it is not "
                           "a trace of `smp run`");
    return none;
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const std::vector<std::string> worlds = header_values(trace.header, "world");
  const std::string name = worlds.empty() ? trace.path + " (world-file)" : worlds.front();
  std::vector<skill::Override> world_sets;
  if (auto parsed = skill::parse_overrides(header_values(trace.header, "set")))
    world_sets = skill::split_overrides(*parsed).world;
  return load_world_text(text, name, world_sets);
}

}  // namespace smp::sim
