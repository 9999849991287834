#pragma once
// The values of one trial of a sweep, a pure function of the sweep and the trial's index: the
// same whatever order or thread the trials run in. Trial i runs with seed `seed + i` (the
// world's random streams); its draws come from their own stream per parameter, seeded from
// (seed, i, the parameter's index), so adding a parameter changes no other's draws. Grids:
// trial i takes grid point i mod grid_points(), the last grid parameter changing fastest.
#include <cstdint>
#include <string>
#include <vector>

#include "smp/skill/loader.h"
#include "smp/montecarlo/sweep_file.h"

namespace smp::montecarlo {

struct TrialValues {
  std::size_t index = 0;
  std::uint64_t seed = 0;          // the world's seed for this trial
  std::vector<double> numbers;     // SI, per parameter (NaN for a non-numeric value)
  std::vector<std::string> texts;  // per parameter, as passed on: "0.000123" (SI) or as written
};

TrialValues sample_trial(const SweepDefinition& sweep, std::size_t index);

// The trial's --set overrides, split as `smp run` splits them (skill/overrides.h): skill
// parameters and world fields.
void overrides_of(const SweepDefinition& sweep, const TrialValues& values,
                  std::vector<skill::Override>& skill, std::vector<skill::Override>& world);
// The same as `smp run --set` values, "name=value": the skill's, then the world's.
std::vector<std::string> override_texts(const SweepDefinition& sweep, const TrialValues& values);

// The seeds of `count` trials from `first` (trial i: first + i). A range that would pass
// 2^64 - 1 wraps onto seeds 0, 1, ...: those of other trials (a tune's training seeds), so it
// is refused wherever seeds are named.
struct SeedRange {
  std::uint64_t first = 0;
  std::uint64_t count = 0;
  bool wraps() const noexcept { return count > 0 && first > UINT64_MAX - (count - 1); }
  std::uint64_t last() const noexcept { return first + (count - 1); }  // (count > 0)
  // "first..last"; for a range that wraps "first..(2^64 - 1 and on past it)".
  std::string text() const;
};
// Both ranges hold a seed in common (neither wraps, each holds one or more).
bool overlap(const SeedRange& a, const SeedRange& b) noexcept;

// A small, fast, portable generator (SplitMix64): the same numbers on every platform, unlike
// the standard distributions.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept;
  double uniform() noexcept;  // in [0, 1), 53 bits
  double normal() noexcept;   // standard normal (Box-Muller)

 private:
  std::uint64_t state_;
};

}  // namespace smp::montecarlo
