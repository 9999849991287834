// Fuzzes the world, sweep and tune file loaders: any input must either load or be refused with a
// FILE:LINE:COLUMN message; never a crash, a hang, an exception or an internal error.
#include <cstdint>
#include <string>

#include "smp/sim/world_file.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/tune_file.h"

namespace {

template <class Load>
void check(const Load& r, bool loaded) {
  if (!loaded && !r.diagnostics.has_errors()) __builtin_trap();  // refused without saying why
  for (const smp::Diagnostic& d : r.diagnostics.all()) {
    if (d.message.starts_with("internal error")) __builtin_trap();  // a loader bug
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto world = smp::sim::load_world_text(text, "fuzz.yaml", {});
  check(world, world.world.has_value());
  const auto sweep = smp::montecarlo::load_sweep_text(text, "fuzz.yaml");
  check(sweep, sweep.sweep.has_value());
  const auto tune = smp::montecarlo::load_tune_text(text, "fuzz.yaml");
  check(tune, tune.tune.has_value());
  return 0;
}
