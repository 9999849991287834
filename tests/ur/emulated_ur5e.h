#pragma once
// The emulated UR5e for the driver's tests: `smp ursim`'s emulated cell (ursim/emulated_cell.h)
// on an address of its own in 127.0.0.0/8 (UR's client library takes the controller's ports
// only), powered on with its brakes released, the DE-9 UR5e cell behind it.
#include <string>

#include "smp/sim/world_file.h"
#include "smp/ursim/emulated_cell.h"

namespace smp::ur::test {

struct EmulatedUr5e {
  explicit EmulatedUr5e(const std::string& host)
      : cell(*sim::load_world_file(SMP_SOURCE_DIR "/worlds/dconnector_9pin_ur5e.yaml").world, {},
             config(host)) {}
  static ursim::EmulatorConfig config(const std::string& host) {
    ursim::EmulatorConfig c;
    c.host = host;
    c.controller.powered_on = true;
    c.controller.brakes_released = true;
    return c;
  }
  ursim::EmulatedCell cell;
};

}  // namespace smp::ur::test
