#include "smp/sim/world_file.h"

#include <fmt/format.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "smp/config/value_reader.h"
#include "smp/config/yaml_text.h"

namespace smp::sim {
namespace {

using config::MapEntry;
using config::ValueReader;
using Reader = std::function<bool(ValueReader&, const YAML::Node&, const std::string&)>;

Reader quantity(double& field, Quantity q) {
  return [&field, q](ValueReader& r, const YAML::Node& n, const std::string& what) {
    const auto v = r.quantity(n, q, what);
    if (v) field = *v;
    return v.has_value();
  };
}

// A 3-vector: [x, y, z], or a mapping of some of x, y, z that changes only those components
// (what a component override `start.position_error.y=1 mm` makes of a field the file omits).
Reader vec3(Vec3& field, Quantity q) {
  return [&field, q](ValueReader& r, const YAML::Node& n, const std::string& what) {
    if (n.IsMap()) {
      const auto entries = r.mapping(n, what);
      if (!entries) return false;
      r.unknown_keys(*entries, {"x", "y", "z"}, what);
      bool ok = true;
      for (const MapEntry& e : *entries) {
        const int i = e.key == "x" ? 0 : e.key == "y" ? 1 : e.key == "z" ? 2 : -1;
        if (i < 0) continue;
        const auto v = r.quantity(e.value, q, what + "." + e.key);
        if (v) field[i] = *v;
        ok = ok && v.has_value();
      }
      return ok;
    }
    if (!n.IsSequence() || n.size() != 3) {
      r.error(n, fmt::format("{}: expected a 3-vector [x, y, z] or a mapping of x, y, z", what));
      return false;
    }
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const auto v = r.quantity(n[static_cast<std::size_t>(i)], q, fmt::format("{}[{}]", what, i));
      if (v) field[i] = *v;
      ok = ok && v.has_value();
    }
    return ok;
  };
}

// A wrench-shaped 6-vector: {force: [..], torque: [..]}.
Reader vec6(Vec6& field, Quantity force, Quantity torque) {
  return [&field, force, torque](ValueReader& r, const YAML::Node& n, const std::string& what) {
    const auto entries = r.mapping(n, what);
    if (!entries) return false;
    r.unknown_keys(*entries, {"force", "torque"}, what);
    bool ok = true;
    for (const MapEntry& e : *entries) {
      if (e.key != "force" && e.key != "torque") continue;
      Vec3 v = e.key == "force" ? Vec3(field.head<3>()) : Vec3(field.tail<3>());
      ok = vec3(v, e.key == "force" ? force : torque)(r, e.value, what + "." + e.key) && ok;
      (e.key == "force" ? field.head<3>() : field.tail<3>()) = v;
    }
    return ok;
  };
}

Reader solimp(std::array<double, 5>& field) {
  return [&field](ValueReader& r, const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() != 5) {
      r.error(n,
              fmt::format("{}: expected the 5 numbers [dmin, dmax, width, midpoint, power]", what));
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < 5; ++i) {
      const auto v = r.quantity(n[i], Quantity::kDimensionless, fmt::format("{}[{}]", what, i));
      if (v) field[i] = *v;
      ok = ok && v.has_value();
    }
    return ok;
  };
}

Reader integer(int& field) {
  return [&field](ValueReader& r, const YAML::Node& n, const std::string& what) {
    const auto v = r.integer(n, what);
    if (v) field = *v;
    return v.has_value();
  };
}

template <class E>
Reader choice(E& field, std::vector<std::string> names) {
  return [&field, names](ValueReader& r, const YAML::Node& n, const std::string& what) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (v == names[i]) {
        field = static_cast<E>(i);
        return true;
      }
    }
    r.error(n, fmt::format("{}: expected {}{}", what, one_of(names), did_you_mean(v, names)));
    return false;
  };
}

// Every field of the world, by its dotted name, in file order of sections.
std::vector<std::pair<std::string, std::vector<std::pair<std::string, Reader>>>> fields(
    WorldConfig& w) {
  using Q = Quantity;
  auto& k = w.connector;
  auto& s = w.sensor;
  auto& g = w.grasp;
  auto& v = w.servo;
  auto& p = w.physics;
  auto& u = w.supervisor;
  return {
      {"connector",
       {{"type", choice(k.type, {"de9", "db25"})},
        {"clearance", quantity(k.clearance, Q::kLength)},
        {"engagement_depth", quantity(k.engagement_depth, Q::kLength)},
        {"wall_thickness", quantity(k.wall_thickness, Q::kLength)},
        {"base_thickness", quantity(k.base_thickness, Q::kLength)},
        {"pin_force_per_contact", quantity(k.pin_force_per_contact, Q::kForce)},
        {"pin_engagement_length", quantity(k.pin_engagement_length, Q::kLength)},
        {"pin_friction_stiffness", quantity(k.pin_friction_stiffness, Q::kDimensionless)},
        {"plug_mass", quantity(k.plug_mass, Q::kMass)},
        {"friction", quantity(k.friction, Q::kDimensionless)}}},
      {"receptacle",
       {{"x", quantity(w.receptacle.x, Q::kLength)},
        {"y", quantity(w.receptacle.y, Q::kLength)},
        {"yaw", quantity(w.receptacle.yaw, Q::kAngle)}}},
      {"start",
       {{"position", vec3(w.start.position, Q::kLength)},
        {"rotation", vec3(w.start.rotation, Q::kAngle)},
        {"position_error", vec3(w.start.position_error, Q::kLength)},
        {"rotation_error", vec3(w.start.rotation_error, Q::kAngle)}}},
      {"sensor",
       {{"bias", vec6(s.bias, Q::kForce, Q::kTorque)},
        {"drift_rate", vec6(s.drift_rate, Q::kDimensionless, Q::kDimensionless)},
        {"drift_walk", vec6(s.drift_walk, Q::kDimensionless, Q::kDimensionless)},
        {"noise_std", vec6(s.noise_std, Q::kForce, Q::kTorque)},
        {"force_resolution", quantity(s.force_resolution, Q::kForce)},
        {"torque_resolution", quantity(s.torque_resolution, Q::kTorque)},
        {"sample_rate", quantity(s.sample_rate, Q::kFrequency)}}},
      {"grasp",
       {{"kind", choice(g.kind, {"rigid", "compliant"})},
        {"linear_stiffness", quantity(g.linear_stiffness, Q::kDimensionless)},
        {"angular_stiffness", quantity(g.angular_stiffness, Q::kDimensionless)},
        {"linear_damping", quantity(g.linear_damping, Q::kDimensionless)},
        {"angular_damping", quantity(g.angular_damping, Q::kDimensionless)},
        {"hinge_armature", quantity(g.hinge_armature, Q::kDimensionless)},
        {"slip_force", quantity(g.slip_force, Q::kForce)},
        {"slip_torque", quantity(g.slip_torque, Q::kTorque)},
        {"gripper_mass", quantity(g.gripper_mass, Q::kMass)},
        {"sensor_to_grasp", quantity(g.sensor_to_grasp, Q::kLength)}}},
      {"servo",
       {{"flange_mass", quantity(v.flange_mass, Q::kMass)},
        {"weld_timeconst", quantity(v.weld_timeconst, Q::kTime)},
        {"weld_dampratio", quantity(v.weld_dampratio, Q::kDimensionless)},
        {"weld_solimp", solimp(v.weld_solimp)},
        {"flange_to_sensor", quantity(v.flange_to_sensor, Q::kLength)},
        {"max_linear_velocity", quantity(v.max_linear_velocity, Q::kVelocity)},
        {"max_angular_velocity", quantity(v.max_angular_velocity, Q::kAngularVelocity)},
        {"max_linear_acceleration", quantity(v.max_linear_acceleration, Q::kAcceleration)},
        {"max_angular_acceleration", quantity(v.max_angular_acceleration, Q::kDimensionless)}}},
      {"physics",
       {{"control_period", quantity(p.control_period, Q::kTime)},
        {"timestep", quantity(p.timestep, Q::kTime)},
        {"gravity", quantity(p.gravity, Q::kAcceleration)},
        {"contact_solimp", solimp(p.contact_solimp)},
        {"contact_timeconst", quantity(p.contact_timeconst, Q::kTime)},
        {"contact_dampratio", quantity(p.contact_dampratio, Q::kDimensionless)},
        {"solver_iterations", integer(p.solver_iterations)},
        {"solver_tolerance", quantity(p.solver_tolerance, Q::kDimensionless)},
        {"max_constraints", integer(p.max_constraints)},
        {"max_contacts", integer(p.max_contacts)}}},
      {"truth",
       {{"seated_depth_tolerance", quantity(w.truth.seated_depth_tolerance, Q::kLength)},
        {"seated_tilt_tolerance", quantity(w.truth.seated_tilt_tolerance, Q::kAngle)}}},
      {"supervisor",
       {{"max_linear_velocity", quantity(u.max_linear_velocity, Q::kVelocity)},
        {"max_angular_velocity", quantity(u.max_angular_velocity, Q::kAngularVelocity)},
        {"max_linear_acceleration", quantity(u.max_linear_acceleration, Q::kAcceleration)},
        {"max_angular_acceleration", quantity(u.max_angular_acceleration, Q::kDimensionless)},
        {"max_force", quantity(u.max_force, Q::kForce)},
        {"max_torque", quantity(u.max_torque, Q::kTorque)},
        {"stale_time", quantity(u.stale_time, Q::kTime)},
        {"stale_fault_time", quantity(u.stale_fault_time, Q::kTime)},
        {"frozen_samples", integer(u.frozen_samples)},
        {"retreat_speed", quantity(u.retreat_speed, Q::kVelocity)},
        {"retreat_time", quantity(u.retreat_time, Q::kTime)}}},
  };
}

}  // namespace

WorldLoad load_world_text(const std::string& text, const std::string& file,
                          const std::vector<Override>& overrides) {
  WorldLoad out;
  Diagnostics& d = out.diagnostics;
  auto root = config::parse_yaml(text, file, d);
  if (!root) return out;
  ValueReader r(file, d);
  WorldConfig w;
  std::map<std::string, Location> places;  // dotted field -> where it was set

  // Overrides replace nodes by dotted name before anything is read.
  std::map<std::string, std::string> override_origin;
  for (const Override& o : overrides) {
    const auto dot = o.name.find('.');
    const std::string origin = fmt::format("--set {}={}", o.name, o.value);
    if (dot == std::string::npos || !root->IsMap()) {
      d.error({origin, 0, 0},
              fmt::format("world field '{}' should be SECTION.FIELD, e.g. 'connector.clearance'",
                          o.name));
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
          d.error({origin, 0, 0}, fmt::format("'{}': {}.{} is not a 3-vector", o.name, section, field));
          continue;
        }
      }
      override_origin[section + "." + field] = origin;
    } catch (const YAML::Exception& e) {
      d.error({origin, 0, 0}, fmt::format("the value '{}' is not valid YAML ({})", o.value, e.msg));
    }
  }

  const auto top = r.mapping(*root, "world file");
  if (!top) return out;
  auto table = fields(w);
  std::vector<std::string> sections{"world", "seed"};
  for (const auto& [name, _] : table) sections.push_back(name);
  r.unknown_keys(*top, sections, "world file");

  for (const MapEntry& e : *top) {
    if (e.key == "world") {
      if (auto t = r.text(e.value, "world")) out.name = *t;
      continue;
    }
    if (e.key == "seed") {
      const auto v = r.integer(e.value, "seed");
      if (v && *v < 0)
        r.error(e.value, "seed: must be >= 0");
      else if (v)
        w.seed = static_cast<std::uint64_t>(*v);
      continue;
    }
    const auto section =
        std::find_if(table.begin(), table.end(), [&](const auto& s) { return s.first == e.key; });
    if (section == table.end()) continue;  // reported as an unknown key
    if (e.key == "sensor" && e.value.IsMap() && e.value["model"]) {
      const YAML::Node model = e.value["model"];
      const std::string m = model.IsScalar() ? model.Scalar() : "";
      if (m == "lord_15_50")
        w.sensor = SensorConfig::lord_15_50_class();
      else if (m != "ideal")
        r.error(model, fmt::format("sensor.model: expected 'ideal' or 'lord_15_50'{}",
                                   did_you_mean(m, {"ideal", "lord_15_50"})));
    }
    const auto entries = r.mapping(e.value, e.key);
    if (!entries) continue;
    std::vector<std::string> allowed;
    for (const auto& [key, _] : section->second) allowed.push_back(key);
    if (e.key == "sensor") allowed.push_back("model");
    r.unknown_keys(*entries, allowed, e.key);
    for (const MapEntry& f : *entries) {
      const auto reader = std::find_if(section->second.begin(), section->second.end(),
                                       [&](const auto& x) { return x.first == f.key; });
      if (reader == section->second.end()) continue;
      const std::string dotted = e.key + "." + f.key;
      const auto o = override_origin.find(dotted);
      places[dotted] = o != override_origin.end() ? Location{o->second, 0, 0} : r.loc(f.key_node);
      reader->second(r, f.value, o != override_origin.end() ? o->second : dotted);
    }
  }
  if (d.has_errors()) return out;
  try {
    validate(w);
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    const std::string field = message.substr(0, message.find(' '));
    auto it = places.find(field);
    if (it == places.end()) {  // a section-level rule: point at the section
      for (const auto& [k, loc] : places) {
        if (k.rfind(field, 0) == 0) it = places.find(k);
      }
    }
    d.error(it != places.end() ? it->second : Location{file, 0, 0}, message);
    return out;
  }
  out.world = w;
  return out;
}

WorldLoad load_world_file(const std::string& path, const std::vector<Override>& overrides) {
  WorldLoad r;
  const auto text = config::read_config_file(path, r.diagnostics);
  return text ? load_world_text(*text, path, overrides) : r;
}

}  // namespace smp::sim
