// smp.describe and smp.primitives: the primitive catalog as `smp describe` prints it.
#include <pybind11/stl.h>

#include "bindings.h"
#include "smp/config/params.h"
#include "smp/config/quantity.h"
#include "smp/primitives/catalog.h"
#include "smp/primitives/primitive_text.h"

namespace smp::python {
namespace {

std::string text(std::string_view s) { return std::string(s); }

py::dict describe(const std::string& type) {
  const PrimitiveInfo* info = find_primitive(type);
  if (info == nullptr) {
    std::vector<std::string> names;
    for (const PrimitiveInfo* c : primitive_catalog()) names.emplace_back(c->type);
    throw py::value_error("unknown primitive type '" + type + "'" + did_you_mean(type, names));
  }
  py::dict d;
  d["type"] = text(info->type);
  d["class"] = text(class_name(info->primitive_class()));
  d["summary"] = text(info->summary);
  d["output"] = output_text(*info);
  py::list inputs;
  for (const PortInfo& in : info->inputs) {
    py::dict port;
    port["name"] = text(in.name);
    port["kind"] = in.kind == SignalKind::kSensor ? "sensor" : "action";
    port["doc"] = text(in.doc);
    inputs.append(port);
  }
  d["inputs"] = inputs;
  py::dict params;  // by name, in the table's order
  for (const ParamInfo& p : info->params) {
    py::dict q;
    q["type"] = text(param_type_name(p.type));
    q["unit"] = param_unit_text(p);
    q["valid"] = param_range_text(p);
    q["default"] = param_default_text(p);
    q["required"] = p.required;
    q["doc"] = text(p.doc);
    params[py::str(text(p.name))] = q;
  }
  d["parameters"] = params;
  py::dict sensing;  // name: SI unit ("" dimensionless)
  for (const SensingInfo& s : info->sensing_outputs)
    sensing[py::str(text(s.name))] = text(si_unit(s.quantity));
  d["sensing_outputs"] = sensing;
  d["events"] = event_names(info->events);
  d["text"] = primitive_text(*info);
  return d;
}

std::vector<std::string> primitives() {
  std::vector<std::string> names;
  for (const PrimitiveInfo* c : primitive_catalog()) names.emplace_back(c->type);
  return names;
}

}  // namespace

void bind_describe(py::module_& m) {
  m.def("describe", &describe, py::arg("type"),
        "A primitive type's description: its Table-1 class, summary, output, inputs, "
        "parameters ({name: {type, unit, valid, default, required, doc}}), sensing outputs "
        "({name: unit}), events, and 'text', what `smp describe TYPE` prints. Raises ValueError "
        "for an unknown type, with the closest names.");
  m.def("primitives", &primitives, "Every primitive type, in the catalog's order.");
}

}  // namespace smp::python
