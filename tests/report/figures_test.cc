#include "smp/report/figures.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "smp/control/lockstep.h"
#include "smp/skill/loader.h"
#include "smp/trace/trace_recorder.h"
#include "support/scripted_cell.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

// A folder of its own under the temporary folder, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / fmt::format("smp_figures_test_{}_{}", ::getpid(), name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// The D-connector skill on the scripted cell, traced as smp run traces.
fs::path scripted_trace(const fs::path& dir, bool goal_detection) {
  std::vector<skill::Override> overrides;
  if (!goal_detection) overrides.push_back({"goal_detection", "false"});
  skill::SkillLoad r = skill::load_skill_file(
      std::string(SMP_SOURCE_DIR) + "/tests/skill_files/good/dconnector_scripted.yaml", overrides);
  EXPECT_TRUE(r.skill);
  if (!r.skill) return {};
  skill::SensingChain sensing(r.skill->sensing);
  skill::SkillMachine skill(std::move(*r.skill));
  test::ScriptedRobot robot;
  ControlCycle cycle(robot, sensing, skill);
  const fs::path path = dir / (goal_detection ? "trace.csv" : "trace_no_goal.csv");
  double depth = 0;
  TraceRecorder trace(path.string(), skill, {{"truth.depth", &depth}});
  run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
    depth = -robot.cell.p.z();
    trace.record(c);
  });
  trace.stop();
  return path;
}

bool gnuplot_installed() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

void expect_png(const fs::path& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  EXPECT_GT(fs::file_size(path), 8000u) << path << ": too small to hold a plot";
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  const char png[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  EXPECT_TRUE(in && std::equal(signature, signature + 8, png)) << path << ": not a PNG";
}

TEST(Figures, DrawsFigures5And6AsPngFromAScriptedRun) {
  ASSERT_TRUE(gnuplot_installed())
      << "gnuplot is not installed: it is a project dependency (Debian: "
         "gnuplot-nox), needed by the figures";
  TempDir dir("draw");
  const fs::path path = scripted_trace(dir.path, true);
  const Trace trace = read_trace(path.string());
  ASSERT_GT(trace.rows(), 1000u);
  EXPECT_EQ(report::correlation_column(trace, {}), "mated.value");
  const fs::path out = dir.path / "figures";
  std::vector<std::string> files;
  try {
    files = report::write_figures(trace, out.string());
  } catch (const report::GnuplotError& e) {
    FAIL() << e.what();
  }
  const std::vector<std::string> names = {"fig5a_velocity_commands.png", "fig5b_correlation.png",
                                          "fig6a_correlation.png", "fig6b_cmd_ref.png",
                                          "fig6c_force.png"};
  ASSERT_EQ(files.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(fs::path(files[i]).filename(), names[i]);
    expect_png(out / names[i]);
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, names.size()) << "only the PNGs stay without keep_scripts";
}

// A trace with the cell's ground truth columns also gets truth.png: the depth with the seated
// spans shaded, the offset and tilt, the force. The scripted cell's plug is "seated" below 5 mm.
TEST(Figures, DrawsThePartsTrueMotionWhenTheTraceHasGroundTruth) {
  ASSERT_TRUE(gnuplot_installed());
  TempDir dir("truth");
  skill::SkillLoad r = skill::load_skill_file(std::string(SMP_SOURCE_DIR) +
                                              "/tests/skill_files/good/dconnector_scripted.yaml");
  ASSERT_TRUE(r.skill) << r.diagnostics.text();
  skill::SensingChain sensing(r.skill->sensing);
  skill::SkillMachine skill(std::move(*r.skill));
  test::ScriptedRobot robot;
  ControlCycle cycle(robot, sensing, skill);
  const fs::path path = dir.path / "trace.csv";
  double depth = 0, x = 0, y = 0, z = 0, tilt = 0.01, seated = 0;
  TraceRecorder trace(path.string(), skill,
                      {{"truth.depth", &depth}, {"truth.seated", &seated}, {"truth.x", &x},
                       {"truth.y", &y}, {"truth.z", &z}, {"truth.tilt", &tilt}});
  run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
    z = robot.cell.p.z(), x = robot.cell.p.x(), y = robot.cell.p.y();
    depth = std::max(0.0, -z);
    seated = depth > 5e-3 ? 1.0 : 0.0;
    trace.record(c);
  });
  trace.stop();
  report::FigureOptions options;
  options.keep_scripts = true;
  const fs::path out = dir.path / "figures";
  const std::vector<std::string> files =
      report::write_figures(read_trace(path.string()), out.string(), options);
  EXPECT_NE(std::find(files.begin(), files.end(), (out / "truth.png").string()), files.end());
  expect_png(out / "truth.png");
  std::ifstream gp(out / "truth.gp");
  std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set object rect from"), std::string::npos) << "the seated span shaded";
  EXPECT_NE(script.find("using 1:3"), std::string::npos) << "the lateral offset";
  EXPECT_NE(script.find("using 1:5"), std::string::npos) << "the force";
}

TEST(Figures, KeepsTheScriptsAndDataWhenAskedAndPlotsARunWithoutGoalDetection) {
  ASSERT_TRUE(gnuplot_installed())
      << "gnuplot is not installed: it is a project dependency (Debian: gnuplot-nox)";
  TempDir dir("keep");
  const Trace trace = read_trace(scripted_trace(dir.path, false).string());
  EXPECT_NE(trace.states.back(), "mated");  // the motion went on after mating
  report::FigureOptions options;
  options.keep_scripts = true;
  options.dither_figures = true;
  const auto files = report::write_figures(trace, dir.path.string(), options);
  ASSERT_EQ(files.size(), 5u + 1u + 5u);  // PNGs, the data, one script per figure
  for (std::size_t i = 0; i < 5; ++i) expect_png(files[i]);
  for (const auto& f : files) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_EQ(fs::path(files[5]).filename(), "figures.dat");
}

// A figure gnuplot fails on leaves no PNG (not an empty one), the others are drawn, and the
// error says how many were drawn and which failed. A gnuplot that fails on Fig. 6c stands in
// for the data a figure cannot draw.
TEST(Figures, AFigureThatFailsLeavesNoPngAndTheOthersAreDrawn) {
  ASSERT_TRUE(gnuplot_installed())
      << "gnuplot is not installed: it is a project dependency (Debian: gnuplot-nox)";
  TempDir dir("partial");
  const Trace trace = read_trace(scripted_trace(dir.path, true).string());
  const fs::path fake = dir.path / "gnuplot-failing-on-fig6c";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "case \"$1\" in fig6c_force.gp) echo 'all points y value undefined!';"
                         " exit 1;; esac\n"
                         "exec gnuplot \"$@\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  report::FigureOptions options;
  options.gnuplot = fake.string();
  const fs::path out = dir.path / "figures";
  try {
    report::write_figures(trace, out.string(), options);
    ADD_FAILURE() << "expected FiguresIncomplete";
  } catch (const report::FiguresIncomplete& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("drew 4 of 5 figures; gnuplot failed to draw "
                                                  "fig6c_force.png.part (exit status 1)"))
        << e.what();
    ASSERT_EQ(e.written().size(), 4u);
    for (const std::string& png : e.written()) expect_png(png);
  }
  EXPECT_FALSE(fs::exists(out / "fig6c_force.png"));
  EXPECT_FALSE(fs::exists(out / "fig6c_force.png.part"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 4u);
}

TEST(Figures, RejectsABadAxisAnAbsentCorrelationColumnAndAMissingGnuplot) {
  const Trace trace = parse_trace(
      "t,state,cmd_vx,cmd_vy,cmd_vz,cmd_wx,cmd_wy,cmd_wz,ref_vx,ref_vy,ref_vz,ref_wx,ref_wy,ref_wz,"
      "fx,fy,fz,tx,ty,tz,x,y,z,mated.value\n"
      "0,a,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,\n"
      "0.001,b,1,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1.2\n",
      "mini.csv");
  TempDir dir("reject");
  report::FigureOptions bad_axis;
  bad_axis.axis = 'q';
  EXPECT_THROW(report::write_figures(trace, dir.path.string(), bad_axis), std::runtime_error);
  report::FigureOptions absent;
  absent.correlation = "nope.value";
  try {
    report::write_figures(trace, dir.path.string(), absent);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.value"), std::string::npos) << e.what();
  }
  report::FigureOptions no_gnuplot;
  no_gnuplot.gnuplot = "smp-there-is-no-such-gnuplot";
  try {
    report::write_figures(trace, dir.path.string(), no_gnuplot);
    ADD_FAILURE() << "expected an error";
  } catch (const report::GnuplotError& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      report::write_figures(parse_trace("t,state,fx\n0,a,1\n", "x.csv"), dir.path.string()),
      std::runtime_error);
}

TEST(TraceReader, EmptyCellsReadAsNaNAndTheStateAsText) {
  const Trace t = parse_trace(
      "t,state,cmd_vx,mated.value,truth.depth\n"
      "0.000000,find_edge,0.005,,\n"
      "0.001000,insert,-1e-3,1.23,0.5\r\n"
      "\n");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns,
            (std::vector<std::string>{"t", "state", "cmd_vx", "mated.value", "truth.depth"}));
  EXPECT_EQ(t.states, (std::vector<std::string>{"find_edge", "insert"}));
  EXPECT_DOUBLE_EQ(t.column("t")[1], 0.001);
  EXPECT_DOUBLE_EQ(t.column("cmd_vx")[0], 0.005);
  EXPECT_DOUBLE_EQ(t.column("cmd_vx")[1], -1e-3);
  EXPECT_TRUE(std::isnan(t.column("mated.value")[0]));
  EXPECT_DOUBLE_EQ(t.column("mated.value")[1], 1.23);
  EXPECT_TRUE(std::isnan(t.column("truth.depth")[0]));
  EXPECT_DOUBLE_EQ(t.column("truth.depth")[1], 0.5);
  EXPECT_EQ(t.index("nope"), -1);
  EXPECT_THROW(t.column("nope"), std::runtime_error);
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_trace(text, "run.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(TraceReader, MalformedInputNamesTheFileAndLine) {
  const std::string header = "t,state,cmd_vx,mated.value\n";
  expect_error(header + "0,a,1,\n0.001,a,1\n", "run.csv:3: 3 cells, the header has 4");
  expect_error(header + "0,a,1,\n0.001,a,1,2,3\n", "run.csv:3: 5 cells");
  expect_error(header + "0,a,1,\n0.001,a,fast,\n",
               "run.csv:3: column 'cmd_vx': 'fast' is not a number");
  expect_error(header + "0,a,1.5x,\n", "run.csv:2: column 'cmd_vx'");
  expect_error(header + ",a,1,\n", "run.csv:2: empty time");
  expect_error(header + "0,,1,\n", "run.csv:2: empty state");
  expect_error("time,state\n", "run.csv:1: not a trace");
  expect_error("t,state,x,x\n", "run.csv:1: column 'x' appears twice");
  expect_error("", "run.csv: empty file");
  try {
    read_trace("/nonexistent-folder/trace.csv");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/trace.csv"), std::string::npos)
        << e.what();
  }
}

// The recorder's trace (docs/trace.md): `# ` lines kept as the header, `seq` before `t,state`.
TEST(TraceReader, ReadsTheRecordersSeqColumnAndKeepsTheRerunHeader) {
  const Trace t = parse_trace("# smp-trace: 1\n# skill-file: name: x\n#\nseq,t,state,fx\n"
                              "0,0.001,a,1.5\n1,0.002,b,\n",
                              "run.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"smp-trace: 1", "skill-file: name: x", ""}));
  EXPECT_EQ(t.columns, (std::vector<std::string>{"seq", "t", "state", "fx"}));
  EXPECT_EQ(t.states, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.column("seq"), (std::vector<double>{0, 1}));
  EXPECT_EQ(t.column("t"), (std::vector<double>{0.001, 0.002}));
  EXPECT_EQ(t.column("fx")[0], 1.5);
  EXPECT_TRUE(std::isnan(t.column("fx")[1]));
  expect_error("seq,t,state\n0,,a\n", "run.csv:2: empty time");
  expect_error("seq,t,state\n0,0,\n", "run.csv:2: empty state");
  expect_error("seq,state,t\n", "run.csv:1: not a trace");
  expect_error("seq,t,state\n# late\n", "run.csv:2:");  // a comment after the header is a row
}

// Settling rows (empty t and state) are skipped unless asked for; text columns stay strings.
TEST(TraceReader, SettlingRowsAndTextColumns) {
  const std::string text =
      "seq,t,state,phase,events,supervisor,fx\n"
      "0,,,settling,,ok,0.25\n"
      "1,0.000000,a,running,e.contact e.limit,hold,1e-05\n";
  const Trace skill = parse_trace(text, "run.csv");
  ASSERT_EQ(skill.rows(), 1u);
  EXPECT_EQ(skill.text_column("events")[0], "e.contact e.limit");
  EXPECT_EQ(skill.text_column("supervisor")[0], "hold");
  EXPECT_EQ(skill.column("fx")[0], 1e-05);
  EXPECT_TRUE(std::isnan(skill.column("events")[0]));
  const Trace all = parse_trace(text, "run.csv", TraceRows::kAll);
  ASSERT_EQ(all.rows(), 2u);
  EXPECT_EQ(all.states[0], "");
  EXPECT_TRUE(std::isnan(all.column("t")[0]));
  EXPECT_EQ(all.text_column("phase"), (std::vector<std::string>{"settling", "running"}));
  EXPECT_THROW(all.text_column("fx"), std::runtime_error);
  expect_error("seq,t,state,phase\n0,,,running\n", "run.csv:2: empty time");
}

TEST(TraceReader, ReadsBackTheRecordersTraceWithoutTheSettlingRows) {
  TempDir dir("read");
  const Trace t = read_trace(scripted_trace(dir.path, true).string());
  ASSERT_GT(t.rows(), 0u);
  EXPECT_EQ(t.columns[0], "seq");
  EXPECT_EQ(t.columns.back(), "robot.fault");
  EXPECT_TRUE(t.has("truth.depth"));
  for (const std::string& phase : t.text_column("phase")) EXPECT_NE(phase, "settling");
  EXPECT_GT(t.column("seq").front(), 0.0);  // the settling rows came first
  EXPECT_EQ(read_trace((dir.path / "trace.csv").string(), TraceRows::kAll).column("seq").front(), 0.0);
  const auto& corr = t.column("mated.value");
  EXPECT_TRUE(std::isnan(corr.front()));  // none before its first full period
  EXPECT_TRUE(std::isfinite(corr.back()));
  EXPECT_EQ(t.states.front(), "find_edge");
  EXPECT_EQ(t.states.back(), "mated");
  for (const auto& c : t.columns) EXPECT_EQ(t.column(c).size(), t.rows()) << c;
}

}  // namespace
}  // namespace smp
