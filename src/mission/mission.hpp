// The mission format, version 1 (shared/SPEC.md, "Mission file"; share/mission.schema.json is
// the same format as a JSON Schema): the typed mission, its parser and its check against the
// robot. Parsing checks the format only; validateMissionAgainstRobot then checks names and limits
// against the loaded URDF. Every failure throws InputError(file, JSON pointer, what is wrong and
// what would be right). Units are SI (m, rad, s); poses are in the inertial (world) frame.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rnsplan {

class RobotModel;

inline constexpr int kMissionFormatVersion = 1;

// Joint name -> position (rad; m for prismatic joints), sorted by name.
using JointValues = std::map<std::string, double>;

// A pose as the mission writes it: translation (m) and URDF fixed-axis roll-pitch-yaw (rad).
struct Pose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll), rpy = (roll, pitch, yaw).
Eigen::Isometry3d poseToIsometry(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

enum class WheelMode { Off, Assist, Only };
// RrtConnect: bidirectional search with the RNS steering function (planners/steered_planner);
// the others are OMPL control-based planners over steering laws (planners/rns_planner).
enum class PlannerAlgorithm { Rrt, Sst, Kpiece, Est, Pdst, RrtConnect };

// The names used in the mission file: "off", "assist", "only"; "rrtconnect", "rrt", "sst", ...
const char* toString(WheelMode mode);
const char* toString(PlannerAlgorithm algorithm);

// A parsed mission. Built only by the parsers below and then passed around as const Mission&;
// copy it to apply command-line overrides (e.g. planner.seed).
struct Mission {
  struct Robot {
    std::string urdf;       // as written in the mission
    std::string urdf_path;  // resolved against the mission file's directory; the file exists
    std::vector<std::string> reaction_wheels;  // joint names, no repeats
    std::vector<std::pair<std::string, std::string>> disabled_collisions;  // link name pairs
    // robot.srdf resolved against the mission file's directory (the file exists); empty when the
    // mission names none (then an SRDF beside the URDF is used when there is one: srdf.hpp).
    std::string srdf_path;
    JointValues locked_joints;  // held at these positions and merged into their parent as fixed
    double padding_m = 0.0;  // clearance margin between any two checked shapes, m, >= 0
  };

  struct Start {
    JointValues joints;  // joints not named start at 0; everything starts at rest
    Pose base_pose;      // X_WB of the base at t = 0 (default identity)
  };

  struct Obstacle {
    enum class Shape { Box, Sphere, Cylinder, Mesh };
    std::string name;  // unique among the obstacles
    Shape shape = Shape::Box;
    Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths, m (Box)
    double radius = 0.0;                                  // m (Sphere, Cylinder)
    double length = 0.0;                                  // m, along the local z (Cylinder)
    std::string mesh_path;  // resolved against the mission file's directory; exists (Mesh)
    Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  // (Mesh)
    Pose pose;  // shape frame in the inertial frame; centred on the origin (URDF convention)
  };

  // Some or all arm joints; the others are free.
  struct JointGoal {
    JointValues joints;  // at least one
  };

  // The origin of a link's URDF frame at xyz; with rpy, the frame's orientation as well.
  struct LinkGoal {
    std::string link;
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> rpy;  // absent: position-only goal
  };

  struct Tolerance {
    double position_m = 0.005;     // distance of the link origin from xyz, m, > 0
    double orientation_rad = 0.02; // rotation angle between link frame and rpy, rad, > 0
    double joint_rad = 0.01;       // largest |error| over the goal's joints, rad (m), > 0
  };

  struct Task {
    std::string name;  // unique among the tasks
    std::variant<JointGoal, LinkGoal> goal;
    Tolerance tolerance;
  };

  struct Reaction {
    WheelMode wheels = WheelMode::Off;  // Assist and Only need robot.reaction_wheels
    double attitude_tolerance_rad = 1e-6;  // > 0
    // Joints that may move to null the reaction; absent = every arm joint. Not wheels.
    std::optional<std::vector<std::string>> compensators;
  };

  struct Limits {
    double joint_velocity_scale = 1.0;       // fraction of each URDF velocity limit, (0, 1]
    double joint_acceleration_rad_s2 = 1.0;  // rad/s^2 (m/s^2 for prismatic joints), > 0
    // rad/s^3 (m/s^3), > 0: bounds the rate of change of the arm joints' acceleration (the
    // timing's smoothing window is 2 joint_acceleration_rad_s2 / joint_jerk_rad_s3).
    double joint_jerk_rad_s3 = kDefaultJointJerk;
    static constexpr double kDefaultJointJerk = 2.0;
    // The mission sets joint_jerk_rad_s3: then the written samples' jerk is a check of "solved"
    // (plan) and "within limits" (simulate); the default only shapes the timing and is reported.
    bool jerk_explicit = false;
  };

  struct Planner {
    PlannerAlgorithm algorithm = PlannerAlgorithm::RrtConnect;
    double time_limit_s = 10.0;  // per task, > 0
    std::uint32_t seed = 1;
    std::optional<std::uint64_t> max_propagations;  // budget per task, >= 1
  };

  struct Output {
    double dt = 0.01;  // sample period of the exported trajectory, s, > 0
  };

  // The base on springs and dampers (dynamics/flexible_base.hpp): one entry per flexible
  // coordinate ("x", "y", "z" in N/m, N s/m; "roll", "pitch", "yaw" in N m/rad, N m s/rad).
  // Absent: the base floats freely (what plan and simulate assume).
  struct FlexibleBase {
    std::vector<std::string> coordinates;  // distinct, from baseCoordinateNames()
    std::vector<double> stiffness, damping;  // >= 0, one per coordinate
  };

  // The dynamic reactionless control experiment of `rnsplan control` (Wimböck et al., IROS
  // 2009, eqs. 7-11; planners/reactionless_control.hpp). The driven subsystem is every joint not
  // in `compensators`: with a spline, the joints of `motion` follow a third-order spline and the
  // others hold their start positions; with a CSV (motion_csv_path), every driven joint follows
  // the C2 interpolant of the CSV (trajectory/sample_interpolation.hpp), shifted by motion_start_s.
  struct Control {
    std::vector<std::string> compensators;  // at least one; not in motion
    JointValues motion;                     // spline: joint -> displacement (rad, m), at least one
    std::string motion_csv_path;            // CSV: resolved path (exists); empty for a spline
    double motion_start_s = 0.0;            // >= 0
    double motion_duration_s = 0.5;         // spline: > 0
    JointValues kp;                         // every moving joint: P gain, N m/rad (N/m), > 0
    double damping_ratio = 0.7;             // K_d = 2 ratio sqrt(K_p H_jj(q)), > 0
    JointValues kd;                         // explicit K_d (N m s/rad) of some joints, >= 0
    bool rns_rate = true;                   // compensating desired rate: "rns" (true) or "zero"
    bool rns_feedback = true;               // compensating feedback: "rns" (true, projected) or "pd"
    double return_s = 0.5;                  // rns: reacting part phased in over this after the motion, >= 0
    double duration_s = 1.5;                // simulated time, > motion end
    double step_s = 5e-4;                   // RK4 step, s
    std::vector<double> phases_s;           // ends of the analysis phases, increasing; empty: the motion's middle and end
    double model_error_mass_fraction = 0.1; // +-fraction on the simulated links' masses; 0 = none
    double condition_warning = 100.0;       // warn when cond(H_bc) exceeds it, >= 1
  };

  // Regression expectations; every key is optional.
  struct Expect {
    std::optional<bool> solved;
    std::optional<double> attitude_error_rad_max;
    std::optional<double> clearance_m_min;
    std::optional<double> duration_s_max;
    std::optional<double> wheel_speed_fraction_max;
    std::optional<double> wheel_torque_fraction_max;
    std::optional<double> planning_time_s_max;
    std::optional<double> task_position_error_m_max;
    std::optional<double> task_orientation_error_rad_max;
    // rnsplan control: peak |base reaction| in the first phase with / without compensation.
    std::optional<double> reaction_ratio_max;
    std::optional<double> reaction_ratio_model_error_max;
  };

  // Inertial identification (`rnsplan identify`): the URDF links whose inertial parameters are
  // unknown, e.g. a grasped payload (a fixed link on the tool); empty when the mission has none.
  struct Identify {
    std::vector<std::string> unknown_links;  // link names, no repeats
  };

  std::string source;  // the mission file as the user named it; the file in every message
  std::string name;    // [A-Za-z0-9][A-Za-z0-9._-]*, so it can name the output folder
  std::optional<std::string> description;
  Robot robot;
  Start start;
  std::vector<Obstacle> environment;
  std::vector<Task> tasks;  // planned in this order; at least one unless `control` is given
  std::optional<FlexibleBase> flexible_base;  // /base/flexible
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // /gravity_m_s2, inertial frame
  std::optional<Control> control;
  Reaction reaction;
  Limits limits;
  Planner planner;
  Output output;
  Expect expect;
  Identify identify;
};

// Deepest nesting of arrays and objects in a JSON input: a mission needs 5 levels; nlohmann's
// dump() and error paths recurse once per level, so 70 000 levels overflow the stack.
inline constexpr int kMaxJsonDepth = 64;

// Throws InputError ("path: line L, column C: ...") when `text` nests arrays and objects deeper
// than kMaxJsonDepth or holds a NUL byte (text after a NUL is not JSON). Cheap: one pass over the
// bytes, strings skipped; run it before nlohmann parses the text.
void checkJsonText(const std::string& text, const std::string& path);

// Parses the JSON text of an input file read from `path` (missions, trajectory.json): checked
// by checkJsonText, a repeated key refused (nlohmann keeps the last), a syntax error placed as
// "line L, column C" and a number beyond a double by its JSON pointer.
nlohmann::json parseJsonText(const std::string& text, const std::string& path);

// Reads and parses a mission file (readInputFile, parseJsonText). A JSON syntax error is reported as "line L, column C".
Mission parseMissionFile(const std::string& path);

// Checks the format of a parsed document and builds the mission. source_path is the mission
// file's name: it appears in messages and relative paths (urdf, meshes) are resolved against its
// directory. Referenced files must exist.
Mission parseMissionJson(const nlohmann::json& doc, const std::string& source_path);

// The robot of a mission: its URDF with robot.locked_joints locked (errors name the mission
// file and /robot/locked_joints).
RobotModel loadMissionRobot(const Mission& mission, bool strict_inertia = false);

// Checks the mission against its robot: joints and links named in start, goals,
// disabled_collisions, reaction_wheels, compensators and identify.unknown_links exist, joint values lie within the URDF
// limits, wheels are continuous joints on the base (validateWheels), compensators are not wheels
// and goals do not name wheels.
void validateMissionAgainstRobot(const Mission& mission, const RobotModel& model);

// The message for a /control/duration_s that does not reach past the driven motion's end (s).
std::string controlTooShort(double duration_s, double motion_end_s);

// Goals of continuous joints moved by whole turns to the equivalent angle nearest the joint's
// start value (the planner bounds a continuous joint to one turn either way of its start, so
// a goal of 45 rad, degrees written as radians, would be out of reach). Returns one note per
// goal moved ("task "t": continuous joint "j" goal 45 rad is 1.0177 rad plus 7 turns; ..."),
// for the caller to show. Call after validateMissionAgainstRobot.
std::vector<std::string> wrapContinuousJointGoals(Mission& mission, const RobotModel& model);

// Angles that look like degrees: rpy components beyond pi (goals, obstacles, base pose) and
// goals of revolute joints beyond 2 pi. One warning each, naming the JSON pointer.
std::vector<std::string> degreeLikeAngles(const Mission& mission, const RobotModel& model);

}  // namespace rnsplan
