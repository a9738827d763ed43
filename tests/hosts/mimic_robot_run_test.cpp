// End-to-end on the paper's robots (issue 12): the shipped robot pipelines in both backends,
// what a robot run writes (joints, the frame's path, the posture), its errors, and
// `mimic describe <robot>`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "host_support.hpp"

using namespace mimic::test;

// Issue 12: the shipped robot pipelines learn a point-to-point skill on each robot, in joint and
// in task space (the WAM also with the tool's orientation), in both backends (kinematic, and
// simulated in MuJoCo under computed torque), and every reproduction from a
// demonstration's start ends on the demonstrated path (within its width), through the robots'
// clamps and damped least squares.
TEST(MimicRun, RobotPipelinesReproduceAPointToPointSkillOnEachRobotInJointAndTaskSpace) {
  const std::pair<const char*, int> pipelines[] = {
      {"wam_joint", 7},  {"wam_task", 7},    {"wam_task_pose", 7}, {"icub_joint", 17},
      {"icub_task", 17}, {"hoap3_joint", 8}, {"hoap3_task", 8},    {"wam_task_from_joints", 7}};
  for (const auto& [pipeline, dof] : pipelines)
    for (const char* backend : {"kinematic", "mujoco"}) {
      const std::string name = std::string(pipeline) + " (" + backend + ")";
      const fs::path out = scratch(std::string(pipeline) + "_" + backend);
      const EndsOfAttempts e = run_and_measure_ends(
          pipeline, out, std::string(" --set output.plots=false --set robot.backend=") + backend);
      ASSERT_EQ(e.end.size(), 3u) << name;
      for (const double d : e.end) EXPECT_LT(d, e.width) << name;
      std::printf("%s: ends at most %.3g from the path (width %.3g)\n", name.c_str(),
                  *std::max_element(e.end.begin(), e.end.end()), e.width);
      // joints.csv: where the joints were, one named column per joint, every value finite.
      std::ifstream joints(out / "joints.csv");
      std::string header, row;
      ASSERT_TRUE(std::getline(joints, header)) << name << ": no joints.csv";
      const auto columns = std::count(header.begin(), header.end(), ',') + 1;
      EXPECT_EQ(columns, 3 + dof) << header;
      int rows = 0;
      while (std::getline(joints, row)) {
        ++rows;
        EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns - 1);
        EXPECT_EQ(row.find(",,"), std::string::npos) << name << ": a joint value is missing";
      }
      EXPECT_GT(rows, 300) << name;
      // metrics.json: each attempt's clamps, in total and per joint.
      const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
      for (const auto& attempt : m["attempts"]) {
        ASSERT_TRUE(attempt.contains("clamps")) << name;
        for (const char* kind : {"position", "velocity", "effort"})
          EXPECT_GE(attempt["clamps"][kind].get<int64_t>(), 0) << name;
      }
      // task.csv: the robot's frame at every step, by forward kinematics of those joints; in
      // task space it is the state the robot reported (reproductions.csv), to rounding.
      const auto task = csv_rows(out / "task.csv");
      const auto reproduced = csv_rows(out / "reproductions.csv");
      ASSERT_EQ(static_cast<int>(task.size()), rows) << name;
      if (std::string(pipeline).find("task") != std::string::npos) {
        ASSERT_EQ(task.size(), reproduced.size()) << name;
        double worst = 0;
        for (std::size_t k = 0; k < task.size(); ++k)
          for (std::size_t c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(task[k].at(3 + c) - reproduced[k].at(3 + c)));
        EXPECT_LT(worst, 1e-9) << name;
      }
      fs::remove_all(out);
    }
}

// plots/task.png: the frame's path in projections and the robot's posture as sticks, one per
// frame, at four instants of the first attempt (the WAM has its tool, the racket, the elbow's DH
// frame and seven joint frames).
TEST(MimicRun, RobotRunsDrawTheFramesPathAndThePostureAsAStickFigure) {
  const fs::path out = scratch("wam_task_plots");
  const Result r =
      host("run -q " + (fs::path(MIMIC_SOURCE_DIR) / "configs/pipelines/wam_task.toml").string() +
           " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"task.csv", "plots/task.gp", "plots/task_posture.dat",
                        "plots/task_attempts.dat", "plots/task_demos.dat", "plots/joints.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream posture(out / "plots/task_posture.dat");
  int points = 0, blank_runs = 0, blanks = 0;
  for (std::string line; std::getline(posture, line);) {
    if (line.empty()) {
      ++blanks;
      continue;
    }
    if (blanks >= 2) ++blank_runs;  // a new instant
    blanks = 0;
    if (line[0] != '#') ++points;
  }
  EXPECT_EQ(points, 4 * 10 * 2);  // 4 instants, 10 sticks of two ends
  EXPECT_EQ(blank_runs, 3);
  if (fs::exists(out / "plots/trajectories.png")) {  // gnuplot is there: the figure too
    EXPECT_GT(fs::file_size(out / "plots/task.png"), 10000u);
  }
  fs::remove_all(out);
}

// A start the robot cannot take is refused naming the attempt and the start.
TEST(MimicRun, AStartOutOfReachNamesTheAttempt) {
  const fs::path out = scratch("wam_far_start");
  const Result r =
      host("run -q " + (fs::path(MIMIC_SOURCE_DIR) / "configs/pipelines/wam_task.toml").string() +
           " --out " + out.string() +
           " --set 'reproduction.starts=[[3.0, 0.0, 0.5]]' --set output.plots=false");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("attempt 1 (from [3.000000, 0.000000, 0.500000])"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("cannot reach the start"), std::string::npos) << r.output;
  fs::remove_all(out);
}

// Issue 14: a command beyond a joint's limit is clamped by the robot and counted (the default,
// as a real arm's controller does), or, with at_robot_limit = "stop", stops that attempt at the
// first such step, naming the joint; the other attempts run and the run exits with 3. A strong
// perturbation (σ = 50 on iCub in joint space) pushes joints to their velocity limits.
TEST(MimicRun, AtRobotLimitStopStopsTheAttemptThatReachedALimit) {
  const std::string pipeline =
      (fs::path(MIMIC_SOURCE_DIR) / "configs/pipelines/icub_joint.toml").string();
  const fs::path clamp = scratch("icub_limit_clamp"), stop = scratch("icub_limit_stop");
  const std::string common = " --set perturbation.sigma=50 --set output.plots=false";
  const Result clamped = host("run -q " + pipeline + " --out " + clamp.string() + common);
  ASSERT_EQ(clamped.code, 0) << clamped.output;
  const auto m = nlohmann::json::parse(slurp(clamp / "metrics.json"));
  int64_t clamped_steps = 0;
  for (const auto& a : m["attempts"]) clamped_steps += a["clamps"]["velocity"].get<int64_t>();
  ASSERT_GT(clamped_steps, 0) << "the perturbation no longer reaches a limit: the test is vacuous";

  const Result stopped = host("run -q " + pipeline + " --out " + stop.string() + common +
                              " --set reproduction.at_robot_limit=stop");
  EXPECT_EQ(stopped.code, 3) << stopped.output;
  const auto s = nlohmann::json::parse(slurp(stop / "metrics.json"));
  ASSERT_EQ(s["attempts"].size(), m["attempts"].size());
  for (std::size_t a = 0; a < s["attempts"].size(); ++a) {
    SCOPED_TRACE(a);
    const auto& at = s["attempts"][a];
    if (m["attempts"][a]["clamps"]["velocity"].get<int64_t>() == 0) {
      EXPECT_EQ(at["status"], "completed");
      continue;
    }
    EXPECT_EQ(at["status"], "stopped");
    const std::string error = at["error"].get<std::string>();
    EXPECT_NE(error.find("held at its velocity limit in 1 step (at_robot_limit = \"stop\")"),
              std::string::npos)
        << error;
    // Stopped at the step the limit was reached, that step kept.
    EXPECT_LT(at["steps"].get<int64_t>(), m["attempts"][a]["steps"].get<int64_t>());
    EXPECT_NE(error.find(", step " + std::to_string(at["steps"].get<int64_t>() - 1) + ", "),
              std::string::npos)
        << error;
  }
  fs::remove_all(clamp);
  fs::remove_all(stop);
}

// `mimic describe <robot>` lists the joints with their limits and the frames (issue 12).
TEST(MimicRun, DescribeARobotListsItsJointsLimitsAndFrames) {
  const Result r = host("describe wam");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("elbow"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("-0.9"), std::string::npos) << r.output;  // Barrett's Table 6
  EXPECT_NE(r.output.find("  wam_tool <- wam_palm_yaw_joint\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  wam_base_yaw_joint <- base\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("commands: joint space"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Sources: Barrett's WAM Arm User's Manual"), std::string::npos)
      << r.output;
}

// A robot plugin written in plain C with the kinematics extension runs the default pipeline in
// its joint space (the 2-D VITE data read as two joint angles).
TEST(MimicRun, APlainCRobotWithKinematicsRunsAPipeline) {
  const fs::path out = scratch("arm");
  const Result r = host("run -q --out " + out.string() +
                        " --set robot.plugin=" + MIMIC_FIXTURE_DIR + "/mimic_robot_planar_arm.so");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(slurp(out / "metrics.json").find("\"robot\": \"planar_arm\""), std::string::npos);
  fs::remove_all(out);
}
