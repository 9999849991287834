// Fuzzes the skill loader: any input must either load or be refused with a message; it must
// never crash, hang, leak, or hit an internal error. A skill that loads must also build into a
// machine and run a few cycles (the loader promised it was valid).
#include <cstdint>
#include <string_view>

#include "smp/skill/loader.h"
#include "smp/skill/machine.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  smp::skill::SkillLoad r = smp::skill::load_skill_text(text, "fuzz.yaml");
  if (!r.skill) {
    if (!r.diagnostics.has_errors()) __builtin_trap();  // refused without saying why
    for (const smp::Diagnostic& d : r.diagnostics.all()) {
      if (d.message.starts_with("internal error")) __builtin_trap();  // a loader bug
    }
    return 0;
  }
  try {
    smp::skill::SkillMachine machine(std::move(*r.skill));
    machine.start();
    for (int k = 0; k < 50 && !machine.finished(); ++k) {
      machine.bus().t = k * machine.bus().dt;
      machine.step();
    }
  } catch (...) {
    __builtin_trap();  // a loaded skill that cannot be built: the loader missed something
  }
  return 0;
}
