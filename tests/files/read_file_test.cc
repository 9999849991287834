// read_regular_file: folders, devices and pipes refused before a byte is read, the size bound
// checked against the file's real size, a file read whole.
#include "smp/files/read_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace smp::files {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::string& path, std::uintmax_t max_bytes) {
  try {
    read_regular_file(path, max_bytes, "a trace");
  } catch (const ReadError& e) {
    return e.what();
  }
  return "(no error)";
}

class ReadFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / unique_name();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string unique_name() { return "smp_read_file_test_" + std::to_string(::getpid()); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path dir_;
};

TEST_F(ReadFile, ReadsARegularFileWhole) {
  const std::string text("a,b\n1,2\n\0tail", 13);
  EXPECT_EQ(read_regular_file(write("t.csv", text), 13, "a trace"), text);
}

TEST_F(ReadFile, RefusesAFolderADeviceAndAPipeUpFront) {
  EXPECT_EQ(message_of(dir_.string(), 100), dir_.string() + ": is a directory, not a trace");
  EXPECT_EQ(message_of("/dev/zero", 100), "/dev/zero: is a character device, not a trace");
  const std::string fifo = (dir_ / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of(fifo, 100), fifo + ": is a pipe, not a trace");  // and does not block
}

TEST_F(ReadFile, GivesTheFilesRealSizeWhenItIsTooLarge) {
  const std::string path = write("big.csv", std::string(10'500'575, 'x'));
  EXPECT_EQ(message_of(path, 1'048'576),
            path + ": 10500575 bytes, more than the 1048576 bytes a trace may have");
  EXPECT_EQ(read_regular_file(path, 10'500'575, "a trace").size(), 10'500'575u);
}

TEST_F(ReadFile, SaysWhyAMissingFileCannotBeRead) {
  const std::string path = (dir_ / "missing.csv").string();
  EXPECT_EQ(message_of(path, 100), path + ": cannot read it (No such file or directory)");
}

}  // namespace
}  // namespace smp::files
