#include "smp/montecarlo/sampling.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "smp/skill/overrides.h"

namespace smp::montecarlo {

std::uint64_t SplitMix64::next() noexcept {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SplitMix64::normal() noexcept {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string SeedRange::text() const {
  if (count == 0) return "none";
  return wraps() ? fmt::format("{}..(past 2^64 - 1)", first) : fmt::format("{}..{}", first, last());
}

bool overlap(const SeedRange& a, const SeedRange& b) noexcept {
  return a.count > 0 && b.count > 0 && a.first <= b.last() && b.first <= a.last();
}

namespace {
std::uint64_t mix(std::uint64_t x) noexcept { return SplitMix64(x).next(); }
}  // namespace

TrialValues sample_trial(const SweepDefinition& sweep, std::size_t index) {
  TrialValues t;
  t.index = index;
  t.seed = sweep.seed + index;
  // Mixed-radix digits of the grid point, the last grid parameter fastest.
  std::size_t point = index % sweep.grid_points();
  std::vector<std::size_t> digit(sweep.parameters.size(), 0);
  for (std::size_t j = sweep.parameters.size(); j-- > 0;) {
    const Distribution& d = sweep.parameters[j].distribution;
    if (d.kind != DistributionKind::kGrid) continue;
    digit[j] = point % d.values.size();
    point /= d.values.size();
  }
  for (std::size_t j = 0; j < sweep.parameters.size(); ++j) {
    const Distribution& d = sweep.parameters[j].distribution;
    SplitMix64 stream(mix(mix(mix(sweep.seed) + index) + j));
    double x = 0.0;
    std::string text;
    switch (d.kind) {
      case DistributionKind::kFixed:
      case DistributionKind::kGrid: {
        const std::size_t k = d.kind == DistributionKind::kGrid ? digit[j] : 0;
        x = d.numbers[k];
        text = d.values[k];
        break;
      }
      case DistributionKind::kUniform:
        x = d.low + (d.high - d.low) * stream.uniform();
        text = fmt::format("{:.17g}", x);
        break;
      case DistributionKind::kNormal:
        x = d.mean + d.std * stream.normal();
        text = fmt::format("{:.17g}", x);
        break;
    }
    t.numbers.push_back(x);
    t.texts.push_back(std::move(text));
  }
  return t;
}

void overrides_of(const SweepDefinition& sweep, const TrialValues& values,
                  std::vector<skill::Override>& skill, std::vector<skill::Override>& world) {
  std::vector<skill::Override> all;
  for (std::size_t j = 0; j < sweep.parameters.size(); ++j)
    all.push_back({sweep.parameters[j].name, values.texts[j]});
  skill::SplitOverrides split = skill::split_overrides(all);
  skill = std::move(split.skill);
  world = std::move(split.world);
}

std::vector<std::string> override_texts(const SweepDefinition& sweep, const TrialValues& values) {
  std::vector<skill::Override> skill, world;
  overrides_of(sweep, values, skill, world);
  std::vector<std::string> texts;
  for (const auto* list : {&skill, &world})
    for (const skill::Override& o : *list) texts.push_back(o.name + "=" + o.value);
  return texts;
}

}  // namespace smp::montecarlo
