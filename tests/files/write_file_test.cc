// write_file_atomically: the target is replaced whole or left as it was; a full disk (here
// /dev/full's folder cannot hold a temporary file, and a file-size limit stands in for a full
// file system) is an error naming the file and the reason, and leaves no partial file.
#include "smp/files/write_file.h"

#include "smp/files/read_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

namespace smp::files {
namespace {

namespace fs = std::filesystem;

// What the file holds, through the project's own bounded reader.
std::string read(const fs::path& p) { return read_regular_file(p.string(), 1 << 20, "a test file"); }

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("smp_write_file_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {}));
  }
};

TEST(WriteFileAtomically, ReplacesTheFileWholeAndLeavesNothingElse) {
  TempDir dir;
  const fs::path target = dir.path / "summary.json";
  write_file_atomically(target.string(), "{\"old\": 1}\n");
  write_file_atomically(target.string(), "{\"new\": 2}\n");
  EXPECT_EQ(read(target), "{\"new\": 2}\n");
  EXPECT_EQ(dir.entries(), 1u);  // no temporary file left
}

TEST(WriteFileAtomically, AWriteThatDoesNotFitLeavesTheOldFileAndSaysWhy) {
  TempDir dir;
  const fs::path target = dir.path / "results.csv";
  write_file_atomically(target.string(), "old\n");
  // A file-size limit of 1 kB: writing more fails with EFBIG, as a full disk fails with ENOSPC.
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit small = old_limit;
  small.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_file_atomically(target.string(), std::string(4096, 'x'));
  } catch (const WriteError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(message, target.string() + ": cannot write it (File too large)");
  EXPECT_EQ(read(target), "old\n");  // untouched
  EXPECT_EQ(dir.entries(), 1u);      // the temporary file removed
}

TEST(WriteFileAtomically, AFolderThatCannotBeWrittenIsAnError) {
  std::string message;
  try {
    write_file_atomically("/nonexistent-folder/summary.json", "{}");
  } catch (const WriteError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "/nonexistent-folder/summary.json: cannot write it (No such file or directory)");
}

}  // namespace
}  // namespace smp::files
