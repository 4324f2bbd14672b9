// The per-tick CSV log of a closed-loop run (`hzdhlip sim --log`): its columns in one table
// (name, format, value; docs/scenario-format.md, "CSV log"), written a row per control tick
// between the control and the physics. logColumnNames() is the header a reader checks.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "hzdhlip/sim/closed_loop.hpp"

namespace hzdhlip::sim {

// What a row is made of: the loop after its control half, the command, and the true
// kinematics quantities computed for the row.
struct LogTick {
  const ClosedLoop& loop;
  const mjData* d;
  const control::Command& cmd;
  double yaw_rate;                 // true world yaw rate of the torso [rad/s]
  Eigen::Vector3d ang_mom;         // true angular momentum about the COM, world [N m s]
  double yaw_moment[2];            // per foot: vertical moment of its contact forces about the COM [N m]
  double torsion[2];               //   its torsional-friction part [N m]
};

// One column: its name and how it prints its value (fmt, appended to the row).
struct LogColumn {
  const char* name;
  void (*write)(std::string& out, const LogTick& t);
};

// The fixed columns, in order (the actuator torques `tau_<name>` follow them).
const std::vector<LogColumn>& logColumns();
// The header: the fixed columns and one `tau_<actuator>` per actuator of m.
std::vector<std::string> logColumnNames(const mjModel* m);

class SimLog {
 public:
  // Reserves room for `ticks` rows and writes the header.
  SimLog(const mjModel* m, double ticks);
  // One row for the tick (computes the true angular momentum and contact moments).
  void row(const ClosedLoop& loop, const mjData* d, const control::Command& cmd, double yaw_rate);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace hzdhlip::sim
