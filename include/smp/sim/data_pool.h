#pragma once
// The mjData half of the mjModel/mjData split, kept per thread: a sweep's worker runs one trial
// after another, each on a model of the same sizes (model_cache.h), so the data it allocated
// for one trial serves the next, reset by mj_resetData, instead of being allocated (and its
// pages faulted in) again. Setup code: a trial takes its data before its first cycle and gives
// it back after its last.
#include "smp/sim/mujoco_model.h"

namespace smp::sim {

// Data for `m`, reset to m's initial state (mj_resetData): one this thread gave back for a
// model of the same sizes, else newly allocated. @throw std::runtime_error as make_data.
MjDataPtr pooled_data(const mjModel_* m);

// Keeps `d`, made for a model of m's sizes, for this thread's next pooled_data (at most a few
// are kept; the rest are freed).
void give_back(MjDataPtr d, const mjModel_* m) noexcept;

// How many of this thread's pooled_data calls were served from a kept one (for tests).
std::size_t pooled_data_reuses() noexcept;

}  // namespace smp::sim
