#include "video_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace smp::render::test {
namespace {

std::string output_of(const std::string& command) {
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  pclose(p);
  return out;
}

}  // namespace

Probe probe(const std::string& mp4) {
  const std::string text = output_of(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height:format=duration -of default=noprint_wrappers=1 '" +
      mp4 + "'");
  Probe p;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "nb_read_frames") p.frames = std::stoll(value);
    if (key == "width") p.width = std::stoi(value);
    if (key == "height") p.height = std::stoi(value);
    if (key == "duration") p.duration = std::stod(value);
  }
  return p;
}

std::vector<std::vector<std::uint8_t>> grey_frames(const std::string& mp4, int width, int height) {
  const std::string raw =
      output_of("ffmpeg -v error -i '" + mp4 + "' -f rawvideo -pix_fmt gray pipe:1");
  const std::size_t size = static_cast<std::size_t>(width) * height;
  std::vector<std::vector<std::uint8_t>> frames;
  for (std::size_t at = 0; at + size <= raw.size(); at += size)
    frames.emplace_back(raw.begin() + static_cast<std::ptrdiff_t>(at),
                        raw.begin() + static_cast<std::ptrdiff_t>(at + size));
  return frames;
}

PixelStats stats(const std::vector<std::uint8_t>& frame, int width, int height, double top,
                 double bottom, double left, double right) {
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (int r = static_cast<int>(top * height); r < static_cast<int>(bottom * height); ++r) {
    for (int c = static_cast<int>(left * width); c < static_cast<int>(right * width); ++c) {
      const double v = frame[static_cast<std::size_t>(r) * width + c];
      sum += v;
      sum2 += v * v;
      ++n;
    }
  }
  PixelStats s;
  if (n == 0) return s;
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  return s;
}

double difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                  int height, double top, double bottom, double left, double right) {
  double sum = 0.0;
  std::size_t n = 0;
  for (int r = static_cast<int>(top * height); r < static_cast<int>(bottom * height); ++r) {
    for (int c = static_cast<int>(left * width); c < static_cast<int>(right * width); ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * width + c;
      sum += std::abs(static_cast<double>(a[i]) - b[i]);
      ++n;
    }
  }
  return n == 0 ? 0.0 : sum / n;
}

}  // namespace smp::render::test
