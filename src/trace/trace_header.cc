#include "smp/trace/trace_header.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "smp/version.h"

namespace smp {
namespace {

void add_file(std::vector<std::string>& out, const std::string& key, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " for the trace's header");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(key + ": " + line);
  }
}

}  // namespace

std::vector<std::string> trace_preamble() {
  return {"smp-trace: 1", fmt::format("version: {}", version())};
}

std::vector<std::string> header_values(const std::vector<std::string>& header, std::string_view key) {
  std::vector<std::string> out;
  for (const std::string& line : header) {
    std::string_view v(line);
    if (v.size() <= key.size() || !v.starts_with(key) || v[key.size()] != ':') continue;
    v.remove_prefix(key.size() + 1);
    if (v.starts_with(' ')) v.remove_prefix(1);
    out.emplace_back(v);
  }
  return out;
}

std::vector<std::string> rerun_header(const RerunInfo& info) {
  std::vector<std::string> out = trace_preamble();
  std::string rerun = fmt::format("rerun: smp run {} --world {} --seed {}", info.skill_path,
                                  info.world_path, info.seed);
  for (const std::string& s : info.sets) rerun += " --set " + s;
  out.push_back(rerun + fmt::format(" --max-time {:g}", info.max_time));
  out.push_back("skill: " + info.skill_path);
  out.push_back("world: " + info.world_path);
  out.push_back(fmt::format("seed: {}", info.seed));
  for (const std::string& s : info.sets) out.push_back("set: " + s);
  out.push_back(fmt::format("max-time: {:g}", info.max_time));
  add_file(out, "skill-file", info.skill_path);
  add_file(out, "world-file", info.world_path);
  return out;
}

}  // namespace smp
