#include "smp/trace/trace_header.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "smp/version.h"

namespace smp {
namespace {

std::vector<std::string> file_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// What rerun_header writes, header_values reads back: the --set values in order, each file
// line for line, and a key never matches a longer one that starts with it ("skill" is not
// "skill-file", "se" is nothing).
TEST(TraceHeader, HeaderValuesReadBackWhatRerunHeaderWrote) {
  const std::string root = SMP_SOURCE_DIR;
  const RerunInfo info{root + "/skills/dconnector_9pin.yaml", root + "/worlds/dconnector_9pin.yaml",
                       7, {"goal_detection=false", "start.position_error.x=1mm"}, 30.0};
  const std::vector<std::string> h = rerun_header(info);
  const std::vector<std::string> preamble = trace_preamble();
  ASSERT_GE(h.size(), preamble.size());
  EXPECT_EQ(std::vector<std::string>(h.begin(), h.begin() + 2), preamble);
  EXPECT_EQ(preamble[1], std::string("version: ") + std::string(version()));
  EXPECT_EQ(header_values(h, "set"), info.sets);
  EXPECT_EQ(header_values(h, "seed"), std::vector<std::string>{"7"});
  EXPECT_EQ(header_values(h, "skill"), std::vector<std::string>{info.skill_path});
  EXPECT_EQ(header_values(h, "skill-file"), file_lines(info.skill_path));
  EXPECT_EQ(header_values(h, "world-file"), file_lines(info.world_path));
  EXPECT_TRUE(header_values(h, "se").empty());
  EXPECT_EQ(header_values({"set:a=1", "set: b=2", "set"}, "set"), (std::vector<std::string>{"a=1", "b=2"}));
}

}  // namespace
}  // namespace smp
