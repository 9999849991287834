#include "smp/ursim/emulated_cell.h"

#include <utility>

namespace smp::ursim {

EmulatedCell::EmulatedCell(const sim::WorldConfig& world, CellSourceConfig source,
                           EmulatorConfig config, Log log)
    : source_(world, std::move(source), log) {
  emulator_ = std::make_unique<Emulator>(
      source_, std::move(config),
      [this](const Script& script) {
        std::lock_guard lock(mutex_);
        if (running_ != nullptr) source_.run_script(script, running_->controller());
      },
      std::move(log));
  std::lock_guard lock(mutex_);
  running_ = emulator_.get();
}

EmulatedCell::~EmulatedCell() { stop(); }

void EmulatedCell::stop() {
  {
    std::lock_guard lock(mutex_);
    running_ = nullptr;
  }
  emulator_.reset();  // every socket closed, every thread joined
}

}  // namespace smp::ursim
