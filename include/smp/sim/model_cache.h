#pragma once
// Compiled cell models kept for reuse: the mjModel/mjData split of a sweep. A sweep's trials
// mostly differ only in where the tool starts (start.position_error, start.rotation_error);
// compiling the MJCF again for each costs more than a short trial's physics. The cache keeps the
// compiled model of each MJCF text with the start pose left out (the key), and gives a trial a
// copy with its own start pose written in and MuJoCo's pose-dependent constants computed again
// (mj_setConst), which is the model compile_mjcf(make_mjcf(config, layout)) makes, bit for bit
// (tests/sim/model_cache_test.cc compares every array). A world that differs in anything else
// (a drawn friction, mass, clearance, timestep) has another key and is compiled.
// Setup code, thread-safe: one cache serves every worker of a sweep.
#include <cstddef>
#include <list>
#include <mutex>
#include <string>

#include "smp/sim/mjcf.h"
#include "smp/sim/mujoco_model.h"

namespace smp::sim {

class ModelCache {
 public:
  // Keeps the models of at most `capacity` keys, the least recently used dropped first
  // (a compiled cell is 0.1 to 2 MB).
  explicit ModelCache(std::size_t capacity = 8);
  ModelCache(const ModelCache&) = delete;
  ModelCache& operator=(const ModelCache&) = delete;

  // The cell's physics model for this world and layout: a copy of a kept model when one has
  // this key, else compiled (and kept). The caller owns it (a Cell changes its springs).
  // @throw std::runtime_error as compile_mjcf.
  MjModelPtr model(const WorldConfig& config, const CellLayout& layout);

  struct Counts {
    std::size_t hits = 0;    // models given from a kept one
    std::size_t misses = 0;  // models compiled
  };
  Counts counts() const;

 private:
  struct Entry {
    std::string key;  // the MJCF text with the start pose left out
    MjModelPtr model;
  };
  const std::size_t capacity_;
  mutable std::mutex mutex_;  // guards entries_ and counts_
  std::list<Entry> entries_;  // most recently used first
  Counts counts_;
};

// The MJCF text of the cell with the start pose left out: two worlds with the same key compile
// to models that differ only in the start pose (ModelCache's key).
std::string model_key(const WorldConfig& config, const CellLayout& layout);

}  // namespace smp::sim
