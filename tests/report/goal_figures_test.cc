// The goal figures follow the skill the trace was recorded with (report/figures.h): each
// correlation instance its figures, its threshold, its dither's axis; the options still win.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "smp/control/lockstep.h"
#include "smp/report/figures.h"
#include "smp/report/skill_correlations.h"
#include "smp/skill/loader.h"
#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"
#include "support/scripted_cell.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SMP_SOURCE_DIR;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / fmt::format("smp_goal_figures_{}_{}", ::getpid(), name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A trace in memory whose header stores `skill` (and the --set lines) as smp run stores it, with
// a few rows holding the given correlation columns.
Trace stored_skill_trace(const std::string& skill, const std::vector<std::string>& sets,
                         const std::vector<std::string>& correlations) {
  std::string text;
  for (const std::string& line : rerun_header({skill, skill, 1, sets, 60.0}))
    text += "# " + line + "\n";
  std::string columns =
      "t,state,cmd_vx,cmd_vy,cmd_vz,cmd_wx,cmd_wy,cmd_wz,ref_vx,ref_vy,ref_vz,fx,fy,fz";
  for (const std::string& c : correlations) columns += "," + c;
  text += columns + "\n";
  for (int row = 0; row < 4; ++row) {
    text += fmt::format("{},seating,1,2,3,0,0,0,1,2,3,0,0,0", 0.001 * row);
    for (std::size_t k = 0; k < correlations.size(); ++k)
      text += fmt::format(",{}", 1.2 - 0.3 * row);
    text += "\n";
  }
  return parse_trace(text, "stored.csv");
}

TEST(GoalFigures, FindTheSkillsCorrelationsWithTheirThresholdsAndDitherAxes) {
  skill::SkillLoad load =
      skill::load_skill_file(kSource + "/tests/skill_files/good/two_correlations.yaml");
  ASSERT_TRUE(load.skill) << load.diagnostics.text();
  const std::vector<report::SkillCorrelation> c = report::skill_correlations(*load.skill);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].instance, "mated");
  EXPECT_EQ(c[0].column, "mated.value");
  EXPECT_DOUBLE_EQ(c[0].threshold, 0.95);
  EXPECT_TRUE(c[0].below);
  EXPECT_EQ(c[0].dither, "wiggle");
  EXPECT_EQ(c[0].axis, 'x');
  EXPECT_EQ(c[1].instance, "swayed");
  EXPECT_DOUBLE_EQ(c[1].threshold, 0.8);
  EXPECT_EQ(c[1].dither, "sway");
  EXPECT_EQ(c[1].axis, 'y');
}

// The dsub skill as a trace stores it, its recorded --set of the goal threshold applied as smp
// replay applies it: one figure, with the skill's threshold and the x of its wiggle dither.
TEST(GoalFigures, TheDsubSkillsFiguresUseItsOwnThreshold) {
  const std::string dsub = kSource + "/skills/dsub.yaml";
  const Trace plain = stored_skill_trace(dsub, {}, {"mated.value"});
  ASSERT_TRUE(report::trace_skill(plain));
  std::vector<report::GoalFigure> g = report::goal_figures(plain, {});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].column, "mated.value");
  EXPECT_EQ(g[0].suffix, "");
  EXPECT_DOUBLE_EQ(g[0].threshold, 0.95);
  EXPECT_EQ(g[0].axis, 'x');

  const Trace retuned = stored_skill_trace(
      dsub, {"goal_threshold=0.72", "start.position_error.x=0.001"}, {"mated.value"});
  g = report::goal_figures(retuned, {});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_DOUBLE_EQ(g[0].threshold, 0.72) << "the recorded --set is the skill's threshold";
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  TempDir dir("dsub");
  report::FigureOptions options;
  options.keep_scripts = true;
  report::write_figures(retuned, dir.path.string(), options);
  for (const char* script : {"fig5b_correlation.gp", "fig6a_correlation.gp"}) {
    const std::string s = text_of(dir.path / script);
    EXPECT_NE(s.find("0.72 with lines"), std::string::npos) << script << ":\n" << s;
    EXPECT_NE(s.find("'goal threshold 0.72'"), std::string::npos) << script;
    EXPECT_EQ(s.find("0.95"), std::string::npos) << script << ": the default threshold drawn";
  }
  EXPECT_NE(text_of(dir.path / "fig6b_cmd_ref.gp").find("along x"), std::string::npos);
}

// The DE-9 skill has two correlation instances, `mated` and `watch`: a figure each, named by
// the instance. --correlation picks one (under the plain names), keeping the skill's threshold;
// --threshold and --axis replace the skill's.
TEST(GoalFigures, ExplicitOptionsWinOverTheSkill) {
  const Trace trace = stored_skill_trace(kSource + "/skills/dconnector_9pin.yaml",
                                         {"goal_threshold=0.9"}, {"mated.value", "watch.value"});
  std::vector<report::GoalFigure> g = report::goal_figures(trace, {});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].column, "mated.value");
  EXPECT_EQ(g[0].suffix, "_mated");
  EXPECT_EQ(g[1].column, "watch.value");
  EXPECT_EQ(g[1].suffix, "_watch");
  for (const report::GoalFigure& f : g) EXPECT_DOUBLE_EQ(f.threshold, 0.9);

  report::FigureOptions one;
  one.correlation = "watch.value";
  g = report::goal_figures(trace, one);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].column, "watch.value");
  EXPECT_EQ(g[0].suffix, "");
  EXPECT_DOUBLE_EQ(g[0].threshold, 0.9);
  EXPECT_EQ(report::correlation_column(trace, one), "watch.value");

  report::FigureOptions forced;
  forced.threshold = 0.5;
  forced.axis = 'z';
  g = report::goal_figures(trace, forced);
  ASSERT_EQ(g.size(), 2u);
  for (const report::GoalFigure& f : g) {
    EXPECT_DOUBLE_EQ(f.threshold, 0.5);
    EXPECT_EQ(f.axis, 'z');
  }
}

// A skill without a correlation gets no correlation figure, though its trace has `*.value`
// columns: the peg's `depth` is a distance limit (m), not a correlation.
TEST(GoalFigures, ASkillWithoutACorrelationGetsNone) {
  const Trace trace = stored_skill_trace(kSource + "/skills/peg_in_hole.yaml", {}, {"depth.value"});
  ASSERT_TRUE(report::trace_skill(trace));
  EXPECT_TRUE(report::goal_figures(trace, {}).empty());
  EXPECT_EQ(report::correlation_column(trace, {}), "");
  Trace hand = trace;
  hand.header.clear();
  EXPECT_EQ(report::correlation_column(hand, {}), "depth.value") << "without the skill: a guess";
}

// Without a stored skill (an older trace, one made by hand) or with one that does not load, the
// figures guess the column as before and draw 0.95 along x.
TEST(GoalFigures, ATraceWithoutItsSkillFallsBackToTheColumnsName) {
  Trace hand =
      stored_skill_trace(kSource + "/skills/dsub.yaml", {}, {"corr_a.value", "mated.value"});
  hand.header.clear();
  std::vector<report::GoalFigure> g = report::goal_figures(hand, {});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].column, "mated.value");
  EXPECT_DOUBLE_EQ(g[0].threshold, 0.95);
  EXPECT_EQ(g[0].axis, 'x');
  hand.header = {"skill-file: skill: broken", "skill-file: primitives: [1"};
  std::string why;
  EXPECT_FALSE(report::trace_skill(hand, &why));
  EXPECT_FALSE(why.empty());
  g = report::goal_figures(hand, {});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].column, "mated.value");
}

// A run of a skill with two correlations on different dither axes, with different thresholds,
// traced as smp run traces it (the skill file in the header): two sets of goal figures.
TEST(GoalFigures, TwoCorrelationInstancesGetAFigureEachWithTheirThresholdAndAxis) {
  ASSERT_EQ(std::system("gnuplot --version > /dev/null 2>&1"), 0)
      << "gnuplot is not installed: it is a project dependency (Debian: gnuplot-nox)";
  TempDir dir("two");
  const std::string skill_path = kSource + "/tests/skill_files/good/two_correlations.yaml";
  skill::SkillLoad r = skill::load_skill_file(skill_path);
  ASSERT_TRUE(r.skill) << r.diagnostics.text();
  skill::SensingChain sensing(r.skill->sensing);
  skill::SkillMachine skill(std::move(*r.skill));
  test::ScriptedRobot robot;
  ControlCycle cycle(robot, sensing, skill);
  const fs::path path = dir.path / "trace.csv";
  {
    TraceRecorder::Options options;
    options.header = rerun_header({skill_path, kSource + "/worlds/dsub.yaml", 1, {}, 60.0});
    TraceRecorder trace(path.string(), skill, {}, std::move(options));
    run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) { trace.record(c); });
    trace.stop();
  }
  const Trace trace = read_trace(path.string());
  report::FigureOptions options;
  options.keep_scripts = true;
  const fs::path out = dir.path / "figures";
  const std::vector<std::string> files = report::write_figures(trace, out.string(), options);
  std::vector<std::string> pngs;
  for (const std::string& f : files)
    if (f.ends_with(".png")) pngs.push_back(fs::path(f).filename().string());
  EXPECT_EQ(pngs,
            (std::vector<std::string>{"fig5a_velocity_commands.png", "fig5b_correlation_mated.png",
                                      "fig5b_correlation_swayed.png", "fig6a_correlation_mated.png",
                                      "fig6a_correlation_swayed.png", "fig6b_cmd_ref_mated.png",
                                      "fig6b_cmd_ref_swayed.png", "fig6c_force.png"}));
  for (const std::string& fig : {std::string("fig5b"), std::string("fig6a")}) {
    const std::string mated = text_of(out / (fig + "_correlation_mated.gp"));
    const std::string swayed = text_of(out / (fig + "_correlation_swayed.gp"));
    EXPECT_NE(mated.find("using 1:14 with lines lw 1.8 lc rgb '#1f77b4' title 'mated.value'"),
              std::string::npos)
        << mated;
    EXPECT_NE(mated.find("0.95 with lines"), std::string::npos) << mated;
    EXPECT_EQ(mated.find("0.8 with lines"), std::string::npos) << mated;
    EXPECT_NE(swayed.find("using 1:15 with lines lw 1.8 lc rgb '#1f77b4' title 'swayed.value'"),
              std::string::npos)
        << swayed;
    EXPECT_NE(swayed.find("0.8 with lines"), std::string::npos) << swayed;
    EXPECT_NE(swayed.find("'goal threshold 0.8'"), std::string::npos) << swayed;
    EXPECT_EQ(swayed.find("0.95 with lines"), std::string::npos) << swayed;
  }
  // Fig. 6b along each one's dither: v_cmd x is data column 2, y column 3.
  const std::string x = text_of(out / "fig6b_cmd_ref_mated.gp");
  const std::string y = text_of(out / "fig6b_cmd_ref_swayed.gp");
  EXPECT_NE(x.find("'velocity along x (mm/s)'"), std::string::npos) << x;
  EXPECT_NE(x.find("using 1:2 with lines"), std::string::npos) << x;
  EXPECT_NE(y.find("'velocity along y (mm/s)'"), std::string::npos) << y;
  EXPECT_NE(y.find("using 1:3 with lines"), std::string::npos) << y;
  // The data holds both correlations, in the figures' order.
  const std::string data = text_of(out / "figures.dat");
  EXPECT_NE(data.substr(0, data.find('\n')).find("mated.value swayed.value"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "fig5b_correlation.png"));
}

}  // namespace
}  // namespace smp
