// The conversions between the library's types and Python's, and smp.SkillError.
#include <pybind11/numpy.h>

#include <limits>
#include <string>

#include "bindings.h"
#include "smp/skill/overrides.h"

namespace smp::python {
namespace {

using namespace pybind11::literals;

// The module's exception types, made once at import and kept for the process (as pybind11
// keeps its own).
PyObject* skill_error = nullptr;
PyObject* skill_warning = nullptr;

std::string value_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
    return py::repr(v).cast<std::string>();  // Python's repr of a float reads back to it
  if (py::hasattr(v, "item") && py::hasattr(v, "ndim") && v.attr("ndim").cast<int>() == 0)
    return value_text(v.attr("item")());  // a NumPy scalar
  if (py::isinstance<py::sequence>(v) || py::hasattr(v, "tolist")) {
    std::string s = "[";
    for (const py::handle e : py::iter(v)) s += (s.size() > 1 ? ", " : "") + value_text(e);
    return s + "]";
  }
  throw py::type_error("an override's value must be a bool, number, str or sequence, not " +
                       py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

}  // namespace

void bind_errors(py::module_& m) {
  skill_error = PyErr_NewExceptionWithDoc(
      "smp.SkillError",
      "A skill, world or sweep file refused by its loader. Attributes: file, line, column "
      "(1-based; "
      "0: the whole file), message, diagnostics (every message's text); str(): every message, "
      "one a line, as the CLI prints them.",
      PyExc_ValueError, nullptr);
  skill_warning = PyErr_NewExceptionWithDoc(
      "smp.SkillWarning", "A loader's warning about a skill, world or sweep file.",
      PyExc_UserWarning, nullptr);
  if (skill_error == nullptr || skill_warning == nullptr) throw py::error_already_set();
  m.attr("SkillError") = py::handle(skill_error);
  m.attr("SkillWarning") = py::handle(skill_warning);
}

namespace {

// A message as str: bytes of a file that are not UTF-8 kept as surrogates (as os.fsdecode does).
py::str text_of(const std::string& s) {
  PyObject* o =
      PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "surrogateescape");
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

[[noreturn]] void raise(const Diagnostic& first, const std::vector<Diagnostic>& all) {
  std::string text;
  py::list texts;
  for (const Diagnostic& d : all) {
    text += (text.empty() ? "" : "\n") + d.text();
    texts.append(text_of(d.text()));
  }
  py::object e = py::handle(skill_error)(text_of(text));
  e.attr("file") = text_of(first.where.file);
  e.attr("line") = first.where.line;
  e.attr("column") = first.where.column;
  e.attr("message") = text_of(first.message);
  e.attr("diagnostics") = texts;
  PyErr_SetObject(skill_error, e.ptr());
  throw py::error_already_set();
}

}  // namespace

[[noreturn]] void raise_error(const Diagnostic& error) { raise(error, {error}); }

void raise_if_errors(const Diagnostics& d) {
  for (const Diagnostic& m : d.all())
    if (m.severity == Severity::kError) raise(m, d.all());
  for (const Diagnostic& m : d.all())
    if (PyErr_WarnEx(skill_warning, m.text().c_str(), 2) != 0) throw py::error_already_set();
}

std::vector<std::string> set_texts(const py::handle& overrides) {
  std::vector<std::string> sets;
  if (overrides.is_none()) return sets;
  for (const auto& [name, value] : overrides.cast<py::dict>())
    sets.push_back(py::str(name).cast<std::string>() + "=" + value_text(value));
  return sets;
}

std::vector<skill::Override> parse_set_texts(const std::vector<std::string>& sets) {
  std::string bad;
  auto parsed = skill::parse_overrides(sets, &bad);
  if (!parsed) throw py::value_error("an override expects name=value, got '" + bad + "'");
  return std::move(*parsed);
}

namespace {

std::string type_name(const py::handle& v) {
  return py::str(py::type::of(v).attr("__name__")).cast<std::string>();
}

}  // namespace

std::string path_text(const py::handle& path, const char* name) {
  py::object p;
  try {
    p = py::module_::import("os").attr("fspath")(path);
  } catch (const py::error_already_set&) {
    throw py::type_error(std::string(name) + ": expected a path (str or os.PathLike), got " +
                         type_name(path));
  }
  if (py::isinstance<py::bytes>(p)) p = py::module_::import("os").attr("fsdecode")(p);
  const std::string text = p.cast<std::string>();
  if (text.find('\0') != std::string::npos)
    throw py::value_error(std::string(name) + ": the path " + py::repr(p).cast<std::string>() +
                          " has a NUL character (the system would read it cut there)");
  return text;
}

long long whole_argument(const py::handle& value, const char* name, long long low, long long high) {
  const bool integer = !py::isinstance<py::bool_>(value) && py::hasattr(value, "__index__") &&
                       !py::isinstance<py::float_>(value);
  if (!integer)
    throw py::type_error(std::string(name) + ": expected a whole number, got " + type_name(value) +
                         " " + py::repr(value).cast<std::string>());
  const py::int_ n = py::module_::import("operator").attr("index")(value);
  if (n < py::int_(low) || n > py::int_(high))
    throw py::value_error(std::string(name) + ": " + py::repr(n).cast<std::string>() +
                          " is not a whole number from " + std::to_string(low) + " to " +
                          std::to_string(high));
  return n.cast<long long>();
}

std::pair<long long, long long> shard_argument(const py::handle& value) {
  const bool pair =
      (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) && py::len(value) == 2;
  if (!pair)
    throw py::type_error("shard: expected (K, N), two whole numbers (shard K of N), got " +
                         type_name(value) + " " + py::repr(value).cast<std::string>());
  const py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  // Whole numbers here; 1 <= K <= N is the sweep's to check, with the trials it has.
  constexpr long long kLeast = std::numeric_limits<long long>::min();
  constexpr long long kMost = std::numeric_limits<long long>::max();
  return {whole_argument(s[0], "shard's K", kLeast, kMost),
          whole_argument(s[1], "shard's N", kLeast, kMost)};
}

py::object json_object(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

py::object number_array(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::object text_array(const std::vector<std::string>& values) {
  py::list items;
  for (const std::string& v : values) items.append(v);
  return py::module_::import("numpy").attr("array")(items, "dtype"_a = "str");
}

}  // namespace smp::python
