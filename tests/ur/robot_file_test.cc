// Robot files: the shipped one reads, every field lands where it says, and bad files get a
// FILE:LINE:COLUMN error at the value that is wrong.
#include "smp/ur/robot_file.h"

#include <gtest/gtest.h>

namespace smp::ur {
namespace {

std::string first_error(const RobotLoad& load) {
  for (const Diagnostic& m : load.diagnostics.all())
    if (m.severity == Severity::kError) return m.text();
  return "";
}

TEST(RobotFile, TheShippedEmulatorFileReads) {
  const RobotLoad load = load_robot_file(SMP_SOURCE_DIR "/robots/ur5e_ursim.yaml");
  ASSERT_TRUE(load.robot) << first_error(load);
  const UrRobotConfig& r = *load.robot;
  EXPECT_EQ(r.name, "ur5e_ursim");
  EXPECT_EQ(r.model, UrModel::kUr5e);
  EXPECT_EQ(r.connection.host, "127.0.0.1");
  EXPECT_EQ(r.connection.reverse_port, 50001);
  EXPECT_DOUBLE_EQ(r.tool.tcp_position.z(), 0.1345);
  EXPECT_NEAR(r.tool.tcp_rotation.x(), kPi, 1e-15);  // 180 deg
  EXPECT_DOUBLE_EQ(r.tool.payload_mass, 0.33);
  EXPECT_DOUBLE_EQ(r.task.position.x(), -0.6);
  EXPECT_DOUBLE_EQ(r.limits.max_acceleration, 10.0);
  EXPECT_EQ(r.link.wrench_source, WrenchSource::kFtRawWrench);
  EXPECT_EQ(r.supervisor.frozen_samples, 8);
}

TEST(RobotFile, TheShippedNetFtFileNamesTheSensor) {
  const RobotLoad load = load_robot_file(SMP_SOURCE_DIR "/robots/ur5e_ursim_netft.yaml");
  ASSERT_TRUE(load.robot) << first_error(load);
  const UrRobotConfig& r = *load.robot;
  EXPECT_EQ(r.link.wrench_source, WrenchSource::kNetFt);
  EXPECT_EQ(r.netft.host, "127.0.0.1");
  EXPECT_EQ(r.netft.port, 49152);
  EXPECT_DOUBLE_EQ(r.netft.counts_per_force, 1e6);
  EXPECT_TRUE(r.netft.flange_T_sensor().position.isZero());
}

TEST(RobotFile, FieldsTakeUnitsAndRotationVectors) {
  const RobotLoad load = load_robot_text(R"(
model: ur10e
connection: {host: 10.0.0.2, reverse_port: 50101}
tool: {tcp_position: [0, 0, 0.2], tcp_rotation: [0, 0, 90 deg]}
task: {position: [0.5, 0.1, 0], rotation: [180 deg, 0, 0]}
limits: {max_speed: 20 mm/s}
link: {wrench_source: actual_tcp_force, command_timeout: 10 ms}
)",
                                         "r.yaml");
  ASSERT_TRUE(load.robot) << first_error(load);
  const UrRobotConfig& r = *load.robot;
  EXPECT_EQ(r.connection.reverse_port, 50101);
  EXPECT_NEAR(r.limits.max_speed, 0.02, 1e-15);
  EXPECT_NEAR(r.link.command_timeout, 0.01, 1e-15);
  EXPECT_EQ(r.link.wrench_source, WrenchSource::kActualTcpForce);
  // The TCP turned 90 deg about the flange's z: its x axis is the flange's y.
  EXPECT_NEAR((r.flange_T_tcp().rotation().col(0) - Vec3::UnitY()).norm(), 0.0, 1e-12);
  // The task frame upside down in the base: its z is the base's -z.
  EXPECT_NEAR((r.base_T_task().rotation().col(2) + Vec3::UnitZ()).norm(), 0.0, 1e-12);
  // UR10e: base and shoulder 120 deg/s, the others 180 deg/s.
  const UrJointLimits j = joint_limits(r.model);
  EXPECT_NEAR(j.qd_max[0], 120 * kPi / 180, 1e-12);
  EXPECT_NEAR(j.qd_max[2], kPi, 1e-12);
}

struct BadFile {
  const char* text;
  const char* where;    // "LINE:COLUMN"
  const char* message;  // a part of the message
};

class RobotFileErrors : public testing::TestWithParam<BadFile> {};

TEST_P(RobotFileErrors, AreAtTheValue) {
  const RobotLoad load = load_robot_text(GetParam().text, "bad.yaml");
  EXPECT_FALSE(load.robot);
  const std::string e = first_error(load);
  EXPECT_NE(e.find(std::string("bad.yaml:") + GetParam().where + ":"), std::string::npos) << e;
  EXPECT_NE(e.find(GetParam().message), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    RobotFile, RobotFileErrors,
    testing::Values(
        BadFile{"model: ur5e\n", "1:1", "no 'connection:' section"},
        BadFile{"connection: {reverse_port: 50001}\n", "1:13", "connection.host is required"},
        BadFile{"connection: {host: h, reverse_port: 70000}\n", "1:37", "reverse_port"},
        BadFile{"connection: {host: h}\nmodel: ur7e\n", "2:8", "ur7e"},
        BadFile{"connection: {host: h}\ntool: {tcp_position: [0, 0, 150 kg]}\n", "2:29", "kg"},
        BadFile{"connection: {host: h}\nlimits: {max_speed: 0.5 m/s}\nsupervisor: "
                "{max_linear_velocity: 0.1 m/s}\n",
                "2:21", "above supervisor.max_linear_velocity"},
        BadFile{"connection: {host: h}\nlink: {wrench_source: tcp}\n", "2:23", "wrench_source"},
        BadFile{"connection: {host: h}\ntask: {positon: [0, 0, 0]}\n", "2:8", "position"},
        BadFile{"connection: {host: h}\nlink: {stale_cycles: 0}\n", "2:22", "stale_cycles"},
        BadFile{"connection: {host: h}\nlink: {wrench_source: netft}\n", "2:23",
                "the netft: section needs host"},
        BadFile{"connection: {host: h}\nnetft: {host: s, counts_per_force: -1}\n", "2:36",
                "counts_per_force"}));

TEST(RobotFile, AMissingFileIsNamed) {
  const RobotLoad load = load_robot_file("no/such/robot.yaml");
  EXPECT_FALSE(load.robot);
  EXPECT_NE(first_error(load).find("no/such/robot.yaml"), std::string::npos);
}

}  // namespace
}  // namespace smp::ur
