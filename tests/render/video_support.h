#pragma once
// What the video tests read back from an MP4 with ffmpeg's own tools: its stream's frame count,
// size and duration (ffprobe), and its frames decoded to 8-bit grey (ffmpeg).
#include <cstdint>
#include <string>
#include <vector>

namespace smp::render::test {

struct Probe {
  std::int64_t frames = -1;   // decoded frames
  int width = 0, height = 0;  // px
  double duration = -1.0;     // s, the container's
};
Probe probe(const std::string& mp4);

// Every frame, width * height bytes each, rows top-down.
std::vector<std::vector<std::uint8_t>> grey_frames(const std::string& mp4, int width, int height);

struct PixelStats {
  double mean = 0.0, stddev = 0.0;  // of the grey levels 0-255
};
// Of the rows [top, bottom) and columns [left, right) (fractions of the frame).
PixelStats stats(const std::vector<std::uint8_t>& frame, int width, int height, double top = 0,
                 double bottom = 1, double left = 0, double right = 1);
// Mean absolute difference of two frames over the same region.
double difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                  int height, double top, double bottom, double left, double right);

}  // namespace smp::render::test
