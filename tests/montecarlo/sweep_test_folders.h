#pragma once
// For the tests of a sweep's outputs, shards and merge: temporary folders of this test process
// (ctest runs each test in a process of its own, two at once) and a tiny sweep file written into
// one, beside no skill (its skill's path absolute).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace smp::montecarlo::test {

// A fresh, empty folder under the system's temporary folder, unique to this process.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / fmt::format("smp_{}_{}", name, ::getpid());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// The file's bytes ("" when it cannot be read).
inline std::string text_of_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A sweep of the DE-9 skill: 2 trials x 2 grid points, `max_time_s` (s) each, a drawn start
// error, base seed `seed`.
inline std::string tiny_sweep_text(std::uint64_t seed, double max_time_s) {
  return fmt::format(
      "sweep: tiny\nskill: {}/skills/dconnector_9pin.yaml\ntrials: 2\nseed: {}\nmax_time: {} s\n"
      "parameters:\n  start.position_error.x: {{uniform: [-1 mm, 1 mm]}}\n"
      "  approach_speed: {{grid: [5 mm/s, 8 mm/s]}}\n",
      SMP_SOURCE_DIR, seed, max_time_s);
}

}  // namespace smp::montecarlo::test
