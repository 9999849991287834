#pragma once
// World files (YAML, the same conventions and FILE:LINE:COLUMN errors as skill files; see
// docs/world-files.md) to a validated WorldConfig. Every key is a WorldConfig field by its
// dotted name (`connector.clearance: 0.2 mm`), read by its section's field table (world_config.h,
// world_sections()); quantities take units. Overrides name a field the same way:
// `start.position_error=[0, 1 mm, 0]`, and their errors are at the --set.
#include <optional>
#include <string>
#include <vector>

#include "smp/sim/world_config.h"
#include "smp/diagnostics/diagnostics.h"
#include "smp/skill/loader.h"
#include "smp/trace/trace_reader.h"

namespace smp::sim {

struct WorldLoad {
  std::optional<WorldConfig> world;  // set when there was no error
  std::string name;                  // the file's `world:` name
  Diagnostics diagnostics;
};

// The world file's top-level keys beside its sections (world_sections()): `world` and `seed`.
std::vector<ParamInfo> world_header_fields();

WorldLoad load_world_text(const std::string& text, const std::string& file,
                          const std::vector<skill::Override>& overrides = {});
// From the snapshot's text when one is given (files/file_snapshot.h).
WorldLoad load_world_file(const std::string& path,
                          const std::vector<skill::Override>& overrides = {},
                          files::FileSnapshot* snapshot = nullptr);

// The world a trace was recorded in: its header's stored world file (`world-file:` lines) with
// the run's world --set overrides, as `smp replay` reads it. A relative MJCF path in it is from
// the recorded world file's folder. Diagnostics when it does not load (or when the trace stores
// no world file: a run on a robot).
WorldLoad world_of_trace(const Trace& trace);

}  // namespace smp::sim
