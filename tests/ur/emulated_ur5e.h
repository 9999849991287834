#pragma once
// The emulated UR5e for the driver's tests: `smp ursim`'s emulator on an address of its own in
// 127.0.0.0/8 (UR's client library takes the controller's ports only), powered on with its
// brakes released, the DE-9 UR5e cell behind it, and every program the driver sends run on it.
#include <atomic>
#include <string>

#include "smp/sim/world_file.h"
#include "smp/ursim/cell_source.h"
#include "smp/ursim/emulator.h"

namespace smp::ur::test {

struct EmulatedUr5e {
  explicit EmulatedUr5e(const std::string& host)
      : source(*sim::load_world_file(SMP_SOURCE_DIR "/worlds/dconnector_9pin_ur5e.yaml").world),
        emulator(source, config(host), [this](const ursim::Script& s) {
          if (ursim::Emulator* e = built.load()) source.run_script(s, e->controller());
        }) {
    built.store(&emulator);
  }
  static ursim::EmulatorConfig config(const std::string& host) {
    ursim::EmulatorConfig c;
    c.host = host;
    c.controller.powered_on = true;
    c.controller.brakes_released = true;
    return c;
  }
  ursim::CellSource source;
  std::atomic<ursim::Emulator*> built{nullptr};
  ursim::Emulator emulator;
};

}  // namespace smp::ur::test
