// The files a run writes a row per step: reproductions.csv and, for a robot that tells its
// joints (mimic.robot.kinematics/1), joints.csv. They are written row by row as the loop runs
// (a StepStream), so a run of 10⁷ steps holds no more of them in memory than one row, and each
// is put in place whole (AtomicFile) when the run is done.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "core/common/atomic_file.hpp"
#include "core/runtime/reproduction.hpp"
#include "core/runtime/robot_joints.hpp"

namespace mimic {

class StepFiles : public StepStream {
 public:
  /// reproductions.csv: attempt, step, t, x1..xD, v1..vD, kp, log_likelihood (attempts
  /// numbered from 1; an empty field where κP or L is unknown). With `joints`, joints.csv:
  /// attempt, step, t, then one column per joint, named (empty where the robot did not
  /// answer). Numbers are the shortest text that reads back as the same double.
  /// `rows` (the steps of all attempts) is checked against the space free in `run_dir` first:
  /// at least 8 bytes a field (a comma and seven characters; real rows hold about 20) more than
  /// is free is refused, naming [reproduction] steps, instead of filling the disk.
  StepFiles(const std::filesystem::path& run_dir, int dim, const RobotJoints* joints, double rows);

  /// Throws mimic::Error (io) naming the file once a write has failed (a full disk).
  void record(const StepRecord& step) override;

  /// Puts the files in place. Throws mimic::Error (io) naming a file that could not be written
  /// whole (a full disk).
  void commit();

 private:
  int dim_;
  AtomicFile reproductions_;
  std::optional<AtomicFile> joints_;
};

}  // namespace mimic
