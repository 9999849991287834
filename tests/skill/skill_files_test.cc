// The bad-file corpus: each file in tests/skill_files/bad/ starts with "# expect: MESSAGE", the
// exact first message the loader must give for it (file:line:column included). The project's
// own skills and tests/skill_files/good/ must load without a single message.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "smp/config/yaml_text.h"
#include "smp/skill/loader.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> yaml_files(const std::string& folder) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(fs::path(SMP_SOURCE_DIR) / folder)) {
    if (e.path().extension() == ".yaml") v.push_back(e.path());
  }
  std::sort(v.begin(), v.end());
  return v;
}

TEST(SkillFiles, EveryBadFileFailsWithItsPinnedFirstMessage) {
  const auto files = yaml_files("tests/skill_files/bad");
  EXPECT_GE(files.size(), 40u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = read(path);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << "the first line must be '# expect: MESSAGE'";
    const std::string expected = text.substr(prefix.size(), text.find('\n') - prefix.size());
    const skill::SkillLoad r = skill::load_skill_text(text, path.filename().string());
    EXPECT_FALSE(r.skill);
    ASSERT_FALSE(r.diagnostics.all().empty());
    EXPECT_EQ(r.diagnostics.all().front().text(), expected);
  }
}

TEST(SkillFiles, TheProjectsSkillsAndTheGoodFilesLoadCleanly) {
  auto files = yaml_files("skills");
  const auto good = yaml_files("tests/skill_files/good");
  files.insert(files.end(), good.begin(), good.end());
  ASSERT_FALSE(files.empty());
  for (const fs::path& path : files) {
    const skill::SkillLoad r = skill::load_skill_file(path.string());
    EXPECT_TRUE(r.skill) << r.diagnostics.text();
    EXPECT_TRUE(r.diagnostics.all().empty()) << r.diagnostics.text();
  }
}

TEST(SkillFiles, AFileOverOneMebibyteIsRefused) {
  std::string text = "skill: big\ndescription: '" + std::string((1 << 20) + 10, 'x') + "'\n";
  const skill::SkillLoad r = skill::load_skill_text(text, "big.yaml");
  ASSERT_FALSE(r.skill);
  EXPECT_EQ(r.diagnostics.all().front().text(),
            "big.yaml: error: file is " + std::to_string(text.size()) +
                " bytes; a skill file may be at most 1048576 bytes (1 MiB)");
}

TEST(SkillFiles, AMissingFileIsAnErrorNotACrash) {
  const skill::SkillLoad r = skill::load_skill_file("no/such/skill.yaml");
  ASSERT_FALSE(r.skill);
  EXPECT_EQ(r.diagnostics.all().front().text(),
            "no/such/skill.yaml: error: cannot read it (No such file or directory)");
}

// A folder, a device or a file over the bound is refused before it is read, with its real size
// and the kind of file it was meant to be.
TEST(SkillFiles, AFolderADeviceOrATooLargeFileIsRefusedForWhatItIs) {
  const auto first = [](const skill::SkillLoad& r) { return r.diagnostics.all().front().text(); };
  EXPECT_EQ(first(skill::load_skill_file("/")), "/: error: is a directory, not a skill file");
  EXPECT_EQ(first(skill::load_skill_file("/dev/zero")),
            "/dev/zero: error: is a character device, not a skill file");
  const std::string big = ::testing::TempDir() + "smp_big_world.yaml";
  std::ofstream(big) << std::string(10'500'575, '#');
  Diagnostics d;
  EXPECT_FALSE(config::read_config_file(big, d, "a world file"));
  EXPECT_EQ(d.all().front().text(),
            big + ": error: 10500575 bytes, more than the 1048576 bytes a world file may have");
  std::remove(big.c_str());
}

}  // namespace
}  // namespace smp
