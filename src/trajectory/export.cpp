// CSV/JSON formatting of trajectories, the bound on their size and the warning for large ones.
#include "trajectory/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/errors.hpp"
#include "model/limits.hpp"

namespace rnsplan {
namespace {

void put(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
  out += buf;
}

// Columns of trajectory.csv: t, q, dq and ddq of every joint, the base pose.
double trajectoryColumns(std::size_t joints) { return 1.0 + 3.0 * static_cast<double>(joints) + 7.0; }


}  // namespace

nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string trajectoryCsv(const Trajectory& tr, bool with_twist) {
  std::string out = "t";
  for (const std::string& j : tr.joint_names) out += ",q." + j;
  for (const std::string& j : tr.joint_names) out += ",dq." + j;
  out += ",base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz";
  const bool accelerations = !tr.samples.empty() && carriesAccelerations(tr.samples);  // plans; not records
  if (accelerations)
    for (const std::string& j : tr.joint_names) out += ",ddq." + j;
  out += with_twist ? ",base.vx,base.vy,base.vz,base.wx,base.wy,base.wz\n" : "\n";
  for (const TrajectorySample& s : tr.samples) {
    put(out, s.t);
    for (Eigen::Index i = 0; i < s.q.size(); ++i) out += ",", put(out, s.q(i));
    for (Eigen::Index i = 0; i < s.dq.size(); ++i) out += ",", put(out, s.dq(i));
    for (int i = 0; i < 3; ++i) out += ",", put(out, s.p_IB(i));
    out += ",", put(out, s.q_IB.w());
    out += ",", put(out, s.q_IB.x());
    out += ",", put(out, s.q_IB.y());
    out += ",", put(out, s.q_IB.z());
    if (accelerations)
      for (Eigen::Index i = 0; i < s.ddq.size(); ++i) out += ",", put(out, s.ddq(i));
    if (with_twist) {
      for (int i = 0; i < 3; ++i) out += ",", put(out, s.v_B(i));
      for (int i = 0; i < 3; ++i) out += ",", put(out, s.w_B(i));
    }
    out += "\n";
  }
  return out;
}

nlohmann::json trajectoryJson(const Trajectory& tr) {
  nlohmann::json j;
  j["joints"] = tr.joint_names;
  j["dt"] = tr.dt;
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskSpan& t : tr.tasks) tasks.push_back({{"name", t.name}, {"start", t.start}, {"end", t.end}});
  j["tasks"] = tasks;
  nlohmann::json samples = nlohmann::json::array();
  for (const TrajectorySample& s : tr.samples) {
    samples.push_back({{"t", s.t},
                       {"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
                       {"dq", std::vector<double>(s.dq.data(), s.dq.data() + s.dq.size())},
                       {"base", {{"xyz", {s.p_IB.x(), s.p_IB.y(), s.p_IB.z()}},
                                 {"quaternion_wxyz", {s.q_IB.w(), s.q_IB.x(), s.q_IB.y(), s.q_IB.z()}}}}});
    if (s.ddq.size() > 0) samples.back()["ddq"] = std::vector<double>(s.ddq.data(), s.ddq.data() + s.ddq.size());
  }
  j["samples"] = samples;
  return j;
}

std::string wheelsCsv(const WheelSchedule& w) {
  std::string out = "t";
  for (const std::string& n : w.wheels) out += ",speed." + n;
  for (const std::string& n : w.wheels) out += ",momentum." + n;
  for (const std::string& n : w.wheels) out += ",torque." + n;
  out += "\n";
  for (std::size_t k = 0; k < w.t.size(); ++k) {
    put(out, w.t[k]);
    for (const auto* v : {&w.speed[k], &w.momentum[k], &w.torque[k]})
      for (Eigen::Index i = 0; i < v->size(); ++i) out += ",", put(out, (*v)(i));
    out += "\n";
  }
  return out;
}

bool trajectoryFits(std::size_t samples, std::size_t joints) {
  return trajectoryColumns(joints) * static_cast<double>(samples) <= limits::kMaxOutputNumbers;
}

void checkTrajectorySize(const std::string& mission_file, double duration_s, std::size_t samples,
                         std::size_t joints, double dt) {
  const double columns = trajectoryColumns(joints);
  if (trajectoryFits(samples, joints)) return;
  const double numbers = columns * static_cast<double>(samples);
  throw InputError(mission_file, "/output/dt",
                   "the plan lasts " + shortNumber(duration_s) + " s: " + shortNumber(static_cast<double>(samples)) +
                       " samples of " + shortNumber(columns) + " columns at output.dt = " + shortNumber(dt) +
                       " s are " + shortNumber(numbers) + " numbers, more than the " +
                       shortNumber(limits::kMaxOutputNumbers) +
                       " rnsplan writes (~0.4 GB of CSV); set output.dt to at least " +
                       shortNumber(duration_s * columns / limits::kMaxOutputNumbers) +
                       " s or split the mission into shorter ones");
}

std::optional<std::string> largeOutputWarning(const Trajectory& trajectory, std::size_t bytes) {
  if (bytes <= kLargeOutputBytes || trajectory.samples.empty()) return std::nullopt;
  char text[256];
  std::snprintf(text, sizeof text,
                "the outputs take %.0f MB (%zu samples over %.0f s at output.dt %g s); a larger output.dt (or "
                "plan --dt) makes them smaller",
                static_cast<double>(bytes) / (1 << 20), trajectory.samples.size(), trajectory.samples.back().t,
                trajectory.dt);
  return std::string(text);
}

}  // namespace rnsplan
