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

// The rerun line is a command a POSIX shell reads back word for word: plain words as they are,
// others single-quoted; the time limit as the shortest text of its double.
TEST(TraceHeader, RerunCommandQuotesForTheShellAndSplitsBack) {
  const RerunInfo info{"my skills/a.yaml",
                       "w.yaml",
                       3,
                       {"approach_speed=5 mm/s", "start.position_error=[0, 1 mm, 0]", "x=it's",
                        "y=0.00012345678901234567"},
                       12.345678901234567};
  const std::string command = rerun_command(info);
  EXPECT_EQ(command,
            "smp run 'my skills/a.yaml' --world w.yaml --seed 3 --set 'approach_speed=5 mm/s' "
            "--set 'start.position_error=[0, 1 mm, 0]' --set 'x=it'\\''s' --set "
            "y=0.00012345678901234567 --max-time 12.345678901234567");
  const auto words = shell_words(command);
  ASSERT_TRUE(words);
  EXPECT_EQ(*words, (std::vector<std::string>{"smp", "run", "my skills/a.yaml", "--world", "w.yaml",
                                              "--seed", "3", "--set", "approach_speed=5 mm/s",
                                              "--set", "start.position_error=[0, 1 mm, 0]", "--set",
                                              "x=it's", "--set", "y=0.00012345678901234567",
                                              "--max-time", "12.345678901234567"}));
  EXPECT_EQ(std::stod((*words).back()), info.max_time);
  EXPECT_EQ(rerun_command({"a.yaml", "", 1, {}, 60.0}), "smp run a.yaml --seed 1 --max-time 60");
  for (const std::string w : {"", "a b", "'", "''", "a'b'c", "$HOME", "\\", "tab\there", "é"})
    EXPECT_EQ(shell_words(shell_quoted(w)), std::vector<std::string>{w}) << w;
  EXPECT_EQ(shell_words(" a  \"b \\\" c\"\\ d 'e'f "),
            (std::vector<std::string>{"a", "b \" c d", "ef"}));
  EXPECT_FALSE(shell_words("a 'b"));
  EXPECT_FALSE(shell_words("a \"b"));
  EXPECT_FALSE(shell_words("a \\"));
  const std::vector<std::string> h =
      rerun_header({std::string(SMP_SOURCE_DIR) + "/skills/dsub.yaml",
                    std::string(SMP_SOURCE_DIR) + "/worlds/dsub.yaml",
                    1,
                    {"a=b c"},
                    60});
  EXPECT_EQ(
      header_values(h, "rerun"),
      std::vector<std::string>{rerun_command({std::string(SMP_SOURCE_DIR) + "/skills/dsub.yaml",
                                              std::string(SMP_SOURCE_DIR) + "/worlds/dsub.yaml",
                                              1,
                                              {"a=b c"},
                                              60})});
  EXPECT_EQ(header_values(h, "max-time"), std::vector<std::string>{"60"});
}

}  // namespace
}  // namespace smp
