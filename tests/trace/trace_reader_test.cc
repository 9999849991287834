// The trace reader's bounds and checks: a folder or a device is refused before a byte is read,
// a line without end is refused at its bound, the format version is checked, each row keeps
// its line in the file for messages.
#include "smp/trace/trace_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace smp {
namespace {

std::string error_of(const auto& read) {
  try {
    read();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TraceReader, RefusesADeviceOrAFolderBeforeReading) {
  // /dev/zero never ends: read as a file it used to fill the memory.
  EXPECT_EQ(error_of([] { read_trace("/dev/zero"); }),
            "/dev/zero: is a character device, not a trace");
  EXPECT_EQ(error_of([] { read_trace("/"); }), "/: is a directory, not a trace");
}

TEST(TraceReader, RefusesALineLongerThanItsBound) {
  const std::string text = "t,state\n" + std::string(kMaxTraceLine + 1, '0') + "\n";
  EXPECT_EQ(error_of([&] { parse_trace(text, "long.csv"); }),
            "long.csv:2: a line of 1048577 bytes, more than the 1048576 a trace's line may "
            "have: not a trace");
  // At the bound it is read (and found malformed for what it is, not for its length).
  const std::string at_bound = "t,state\n" + std::string(kMaxTraceLine, '0') + "\n";
  EXPECT_EQ(error_of([&] { parse_trace(at_bound, "long.csv"); }),
            "long.csv:2: 1 cells, the header has 2");
}

TEST(TraceReader, ChecksTheFormatVersion) {
  EXPECT_EQ(parse_trace("# smp-trace: 1\nt,state\n0,a\n", "ok.csv").rows(), 1u);
  EXPECT_EQ(error_of([] { parse_trace("# version: 0.1.0\n# smp-trace: 99\nt,state\n", "new.csv"); }),
            "new.csv:2: trace format 99; this smp reads format 1 (docs/trace.md)");
  EXPECT_EQ(error_of([] { parse_trace("# smp-trace: one\nt,state\n", "bad.csv"); }),
            "bad.csv:1: 'smp-trace: one': the format is a whole number");
  // A `smp-trace:` inside a stored file of the header is not the trace's own line.
  EXPECT_EQ(parse_trace("# skill-file: smp-trace: 7\nt,state\n0,a\n", "ok.csv").rows(), 1u);
}

TEST(TraceReader, KeepsEachRowsLineInTheFile) {
  const Trace t = parse_trace("# smp-trace: 1\nseq,t,state,phase\n0,,,settling\n\n1,0,a,skill\n",
                              "t.csv", TraceRows::kAll);
  EXPECT_EQ(t.row_lines, (std::vector<std::size_t>{3, 5}));
  const Trace skill = parse_trace("seq,t,state,phase\n0,,,settling\n1,0,a,skill\n", "t.csv");
  EXPECT_EQ(skill.row_lines, (std::vector<std::size_t>{3}));
}

}  // namespace
}  // namespace smp
