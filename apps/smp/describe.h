#pragma once
// `smp describe [TYPE...]`: what each primitive type is, its Table-1 class, ports, parameters
// (type, unit, range, default), sensing outputs and events; as text or as Markdown.
#include <string>
#include <vector>

namespace smp::cli {

// Returns the process exit code: 0, or 2 for an unknown type (with the closest names).
int describe(const std::vector<std::string>& types, bool markdown);

// The reference tables of docs/world-files.md, docs/sweeps.md and docs/tuning.md (every field's
// name, type, unit, range, default and meaning), between the marker lines the docs keep them in.
extern const char* const kReferenceBegin;
extern const char* const kReferenceEnd;
int describe_world_markdown();
int describe_sweep_markdown();
int describe_tune_markdown();

}  // namespace smp::cli
