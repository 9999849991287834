#include "smp/report/skill_graph.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>
#include <variant>

#include "smp/report/gnuplot.h"

namespace smp::report {
namespace {

// A DOT string: in double quotes, with \ and " escaped and a line break as DOT's \n.
std::string dot_quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

template <class T>
std::optional<T> param(const skill::InstanceDef& d, std::string_view name) {
  for (const auto& [index, value] : d.values)
    if (d.info->params[index].name == name && std::holds_alternative<T>(value))
      return std::get<T>(value);
  for (const ParamInfo& p : d.info->params)
    if (p.name == name && std::holds_alternative<T>(p.default_value))
      return std::get<T>(p.default_value);
  return std::nullopt;
}

// "find_edge/distance" as "4.2 mm down"; "... along [1, 0, 0] (tool)" for another direction.
std::string distance_label(const skill::InstanceDef& d) {
  const double limit = param<double>(d, "limit").value_or(NAN);
  const Vec3 u = param<Vec3>(d, "direction").value_or(Vec3::Zero());
  const bool task = param<std::string_view>(d, "frame").value_or("tool") == "task";
  std::string where;
  if (u.isZero()) where = "away";
  else if (task && u.normalized().isApprox(-Vec3::UnitZ())) where = "down";
  else if (task && u.normalized().isApprox(Vec3::UnitZ())) where = "up";
  else where = fmt::format("along [{:g}, {:g}, {:g}] ({})", u.x(), u.y(), u.z(), task ? "task" : "tool");
  return fmt::format("{:g} mm {}", limit * 1e3, where);
}

// What a transition's event says: "edge.contact", a state's timeout as "after 10 s", its
// distance as "4.2 mm down".
std::string event_label(const skill::SkillDefinition& skill, const skill::TransitionDef& t) {
  const skill::InstanceDef& d = skill.instances[t.instance];
  if (d.role == skill::InstanceRole::kHidden && d.info->type == "timeout")
    return fmt::format("after {:g} s", param<double>(d, "duration").value_or(NAN));
  if (d.role == skill::InstanceRole::kHidden && d.info->type == "distance_limit")
    return distance_label(d);
  return fmt::format("{}.{}", d.name, event_name(t.event));
}

std::string state_node(const skill::SkillDefinition& skill, const skill::StateDef& s) {
  if (s.final) {
    return fmt::format(
        "  {} [shape=box, style=\"rounded,filled\", peripheries=2, fillcolor={}, label={}];\n",
        dot_quoted(s.name), s.success ? "\"#c7e9c0\"" : "\"#fcbba1\"",
        dot_quoted(fmt::format("{}\n{}", s.name, s.success ? "success" : "failure")));
  }
  std::string runs;
  for (const std::size_t i : s.run) {
    if (skill.instances[i].role == skill::InstanceRole::kHidden) continue;
    runs += (runs.empty() ? "" : ", ") + skill.instances[i].name;
  }
  return fmt::format("  {} [shape=box, style=rounded, label={}];\n", dot_quoted(s.name),
                     dot_quoted(runs.empty() ? s.name : fmt::format("{}\n[{}]", s.name, runs)));
}

}  // namespace

std::string skill_dot(const skill::SkillDefinition& skill, const TransitionCounts* counts) {
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "digraph {} {{\n", dot_quoted(skill.name));
  fmt::format_to(it, "  graph [rankdir=TB, fontname=\"Helvetica\", label={}, labelloc=t];\n",
                 dot_quoted(counts ? fmt::format("{}: transitions taken in {} trials", skill.name,
                                             counts->trials)
                               : skill.name));
  fmt::format_to(it, "  node [fontname=\"Helvetica\", fontsize=11];\n");
  fmt::format_to(it, "  edge [fontname=\"Helvetica\", fontsize=10];\n");
  fmt::format_to(it, "  start [shape=point, width=0.12];\n  start -> {};\n",
                 dot_quoted(skill.states[skill.initial].name));
  for (const skill::StateDef& s : skill.states) fmt::format_to(it, "{}", state_node(skill, s));
  for (const skill::StateDef& s : skill.states) {
    for (const skill::TransitionDef& t : s.transitions) {
      const std::string& to = skill.states[t.target].name;
      std::string label = event_label(skill, t), style;
      if (counts) {
        const skill::InstanceDef& d = skill.instances[t.instance];
        const auto found = counts->taken.find(
            {s.name, to, fmt::format("{}.{}", d.name, event_name(t.event))});
        const std::size_t n = found == counts->taken.end() ? 0 : found->second;
        label += fmt::format("\n{} of {}", n, counts->trials);
        const double share =
            counts->trials ? static_cast<double>(n) / static_cast<double>(counts->trials) : 0.0;
        style = n == 0 ? ", style=dashed, color=\"#a0a0a0\", fontcolor=\"#808080\""
                       : fmt::format(", penwidth={:.2f}", 1.0 + 4.0 * std::sqrt(share));
      }
      fmt::format_to(it, "  {} -> {} [label={}{}];\n", dot_quoted(s.name), dot_quoted(to), dot_quoted(label),
                     style);
    }
  }
  out += "}\n";
  return out;
}

void render_dot(const std::string& dot_text, const std::filesystem::path& out,
                std::string_view format) {
  namespace fs = std::filesystem;
  const fs::path source = out.string() + fmt::format(".{}.dot", ::getpid());
  const fs::path partial = out.string() + fmt::format(".{}.part", ::getpid());
  {
    std::ofstream f(source);
    f << dot_text;
    if (!f) throw GraphvizError(fmt::format("cannot write {}", source.string()));
  }
  const gnuplot::CommandResult r = gnuplot::run_command(
      fmt::format("dot -T{} -o {} {}", format, gnuplot::shell_quote(partial.string()),
                  gnuplot::shell_quote(source.string())));
  std::error_code ignored;
  fs::remove(source, ignored);
  if (r.status != 0 || !fs::exists(partial)) {
    fs::remove(partial, ignored);
    throw GraphvizError(
        r.status == 127
            ? std::string("cannot draw the state graph: Graphviz's 'dot' was not found (install "
                          "it, on Debian the package graphviz)")
            : fmt::format("Graphviz's dot failed (exit {}): {}", r.status, r.output));
  }
  fs::rename(partial, out);
}

}  // namespace smp::report
