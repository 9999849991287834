// smp.load_skill: a skill file through the loader `smp validate` and `smp run` use.
#include <pybind11/stl.h>

#include "bindings.h"
#include "smp/skill/definition.h"
#include "smp/skill/overrides.h"

namespace smp::python {
namespace {

// A skill file that loaded: what it is, and how smp.run reads it again (path and overrides).
struct Skill {
  std::string path;               // as given
  std::vector<std::string> sets;  // the overrides it was loaded with, name=value
  std::string name, description;
  double control_period = 0.0;  // s
  std::vector<std::string> states, instances;
};

Skill load_skill(const py::object& path, const py::object& overrides) {
  Skill s;
  s.path = path_text(path);
  s.sets = set_texts(overrides);
  const skill::SkillLoad load =
      skill::load_skill_file(s.path, skill::split_overrides(parse_set_texts(s.sets)).skill);
  raise_if_errors(load.diagnostics);
  const skill::SkillDefinition& d = *load.skill;
  s.name = d.name;
  s.description = d.description;
  s.control_period = d.control_period;
  for (const skill::StateDef& state : d.states) s.states.push_back(state.name);
  for (const skill::InstanceDef& instance : d.instances) s.instances.push_back(instance.name);
  return s;
}

}  // namespace

void bind_skill(py::module_& m) {
  py::class_<Skill>(m, "Skill", "A skill file that loaded (smp.load_skill); smp.run takes it.")
      .def_readonly("path", &Skill::path, "the file, as given")
      .def_readonly("overrides", &Skill::sets, "the overrides it was loaded with, name=value")
      .def_readonly("name", &Skill::name)
      .def_readonly("description", &Skill::description)
      .def_readonly("control_period", &Skill::control_period, "s")
      .def_readonly("states", &Skill::states, "the states' names, in file order")
      .def_readonly("instances", &Skill::instances, "the primitive instances' names")
      .def("__repr__",
           [](const Skill& s) { return "<smp.Skill " + s.name + " from " + s.path + ">"; });
  m.def("load_skill", &load_skill, py::arg("path"), py::arg("overrides") = py::none(),
        "Loads and checks a skill file with overrides ({name: value}, as --set name=value; a "
        "dotted name is a world field, kept for smp.run). Raises smp.SkillError at the first "
        "error's file, line and column; "
        "warnings are issued as smp.SkillWarning.");
}

}  // namespace smp::python
