#pragma once
// A world's cell behind an emulated UR controller, as `smp ursim` serves it: the cell
// (CellSource), the emulator's servers on EmulatorConfig::host (RTDE, primary, dashboard), and
// every program a client sends run on the cell. Everything runs on its own threads from
// construction; stop() (or the destructor) closes every socket and joins every thread, after
// which the cell's ground truth and fault records stay readable.
#include <memory>
#include <mutex>

#include "smp/sim/world_config.h"
#include "smp/ursim/cell_source.h"
#include "smp/ursim/emulator.h"
#include "smp/ursim/log.h"

namespace smp::ursim {

class EmulatedCell {
 public:
  // @throw what CellSource throws for the world (no arm, a bad world), or what Emulator throws
  // when a port cannot be listened on; nothing is left running then.
  EmulatedCell(const sim::WorldConfig& world, CellSourceConfig source, EmulatorConfig config,
               Log log = {});
  ~EmulatedCell();
  EmulatedCell(const EmulatedCell&) = delete;
  EmulatedCell& operator=(const EmulatedCell&) = delete;

  // The emulator while it runs (until stop()).
  Emulator& emulator() noexcept { return *emulator_; }
  CellSource& source() noexcept { return source_; }
  const CellSource& source() const noexcept { return source_; }
  // Stops the servers: programs sent from now on are not run. Idempotent.
  void stop();

 private:
  CellSource source_;
  std::mutex mutex_;             // guards running_
  Emulator* running_ = nullptr;  // set once built: programs arrive only after that
  std::unique_ptr<Emulator> emulator_;
};

}  // namespace smp::ursim
