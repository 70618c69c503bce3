// Reading trajectories back from disk: trajectory.csv (SPEC.md "Outputs": t, q.<joint> and
// dq.<joint> for every moving joint, optionally ddq.<joint> for every one, which plans write,
// and the predicted base pose base.x .. base.qz) and
// the task boundaries of trajectory.json. Files need not come from rnsplan: columns may come in
// any order, samples need not be uniform in time, the base columns may be absent. A motion
// record (`simulate --record`, `identify`) may add the base twist in the base frame,
// base.vx, base.vy, base.vz (m/s, the base origin) and base.wx, base.wy, base.wz (rad/s). Every defect
// throws InputError(file, "line L[, column C]", what is wrong) (model/errors.hpp).
#pragma once

#include <string>
#include <vector>

#include "trajectory/trajectory.hpp"

namespace rnsplan {

struct TrajectoryFile {
  // samples in file order (t strictly increasing, at least two); q, dq in the order of the
  // joint names given to the reader; q_IB normalized. dt is the mean sample spacing (the
  // period of a uniform file); tasks is empty (the CSV has no task boundaries).
  Trajectory trajectory;
  bool has_base_pose = false;  // all seven base.* columns present (else p_IB, q_IB are identity)
  bool has_base_twist = false;  // all six twist columns present (else v_B, w_B are zero)
};

// Reads the CSV at path. joint_names: every moving joint of the robot, model order; each needs
// its q.<name> and dq.<name> column, and any other column than these, ddq.*, t and base.* is an
// error. The ddq columns come for every joint or none, the twist columns all six or none.
TrajectoryFile readTrajectoryCsv(const std::string& path, const std::vector<std::string>& joint_names);

// The same for CSV text already in memory; source names it in messages.
TrajectoryFile parseTrajectoryCsv(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& joint_names);

// The "tasks" list of a trajectory.json ({"name", "start", "end"} in seconds, start <= end,
// non-decreasing). Other keys of the file are not read.
std::vector<TaskSpan> readTaskSpans(const std::string& path);

}  // namespace rnsplan
