// Fuzzes the shard manifest reader (`smp sweep merge` reads each shard's shard.json): any text
// must either give a manifest, and the sweep it records, or be refused with a std::runtime_error
// (MergeRefused, manifest_of's); never a crash, a hang or another exception (a JSON library's
// own, such as a number past a double's range, escaped as one).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "smp/montecarlo/shard_manifest.h"
#include "smp/montecarlo/shard_output.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const smp::montecarlo::ShardOutput shard{
        "fuzz", smp::montecarlo::shard_manifest_of_text(text, "fuzz.json")};
    if (shard.manifest.shard.count == 0 || shard.manifest.shard.index >= shard.manifest.shard.count)
      __builtin_trap();  // a shard that is no share of a sweep
    (void)smp::montecarlo::sweep_of_shard(shard);
  } catch (const std::runtime_error&) {
    // refused with a message: fine
  }
  return 0;
}
