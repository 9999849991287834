#pragma once
// Which build of smp runs: what shard.json records so that `smp sweep merge` refuses shards of
// different builds (docs/scale-out.md). Setup code.
#include <string>

namespace smp::montecarlo {

// "0.1.0+<the first 16 hex digits of the running executable's GNU build ID>" (the linker's hash
// of its contents; without one, of the executable's SHA-256; without either, the version alone):
// the build that runs, computed once.
const std::string& build_id();

}  // namespace smp::montecarlo
