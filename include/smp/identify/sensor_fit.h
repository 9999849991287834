#pragma once
// The force/torque sensor read from the identification run's still rows: its sample rate, its
// white noise and its bias. Over the rows of the state `still` (the tool at rest) after its first
// settle_time (the run's start: a cell's part settles in its grasp), each new sample (robot.seq
// changed) counts once. The noise is each channel's standard deviation about a
// straight line in time (what a slow drift adds is taken out); the bias is the mean of the samples
// less the true wrench at rest that the cell computes for the same pose and tool (the tool's
// weight: the world's gripper and part must be the robot's). Uncertainties are 1 sigma for white
// noise: sigma / sqrt(2 (N - 2)) for the noise and sigma / sqrt(N) for the bias. A sensor's own
// quantization is in the noise (a step q adds q^2 / 12 to its variance); a random walk of the
// offset is not in the bias's uncertainty (a second's still rows cannot tell it from the bias).
#include <cstddef>
#include <optional>
#include <string>

#include "smp/identify/cell_replay.h"
#include "smp/identify/identification_trace.h"
#include "smp/spatial/types.h"

namespace smp::identify {

struct SensorFit {
  std::size_t samples = 0;   // new samples in the still rows read
  double duration = 0.0;     // s, from the first of them to the last
  double sample_rate = 0.0;  // Hz, 1 / the median interval of the samples' stamps
  Vec6 noise_std = Vec6::Zero(), noise_se = Vec6::Zero();  // N, N m
  Vec6 bias = Vec6::Zero(), bias_se = Vec6::Zero();        // N, N m
};

inline constexpr const char* kStillState = "still";

// Empty, with the reason in *why, when the trace has no `still_state` visit or fewer than 10
// new samples in it after settle_time (s). `truth`: the replay of the same trace (the true
// wrench per row).
std::optional<SensorFit> fit_sensor(const IdentificationTrace& trace, const CellReplay& truth,
                                    std::string* why, const std::string& still_state = kStillState,
                                    double settle_time = 0.2);

}  // namespace smp::identify
