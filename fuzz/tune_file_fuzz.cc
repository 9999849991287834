// Fuzzes what `smp tune` reads: any text as a tune file must load or be refused with a
// FILE:LINE:COLUMN message, and as the tune.csv and checkpoint.json of a resume (against the
// tests' tiny tune, SMP_FUZZ_TUNE) must be read or refused with a reason; never a crash, a hang,
// an exception or an internal error.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "smp/montecarlo/tune_file.h"
#include "smp/montecarlo/tune_outputs.h"

namespace {

const smp::montecarlo::TuneDefinition& fuzz_base_tune() {
  static const smp::montecarlo::TuneDefinition tune = [] {
    const smp::montecarlo::TuneLoad load = smp::montecarlo::load_tune_file(SMP_FUZZ_TUNE);
    if (!load.tune) std::abort();  // the tests' tune must load
    return *load.tune;
  }();
  return tune;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const smp::montecarlo::TuneLoad load = smp::montecarlo::load_tune_text(text, "fuzz.yaml");
  if (!load.tune && !load.diagnostics.has_errors()) __builtin_trap();  // refused without a reason
  for (const smp::Diagnostic& d : load.diagnostics.all())
    if (d.message.starts_with("internal error")) __builtin_trap();  // a loader bug
  std::string why;
  const auto cache = smp::montecarlo::read_tune_csv(fuzz_base_tune(), text, &why);
  if (!cache && why.empty()) __builtin_trap();  // refused without a reason
  (void)smp::montecarlo::checkpoint_signature(text);
  (void)smp::montecarlo::checkpoint_tune_csv(text);
  return 0;
}
