// rnsplan_make_missions: writes missions whose goals are reachable by construction, the
// acceptance suite of "reach every goal a reactionless path can reach" (scripts/bench-reach,
// docs/benchmarks.md). Three kinds of goal, K missions each:
//   walk-joints   the end of a random strictly reactionless walk from the start, as a goal on
//                 every arm joint: the walk itself is a zero-disturbance path to it (the witness);
//   walk-tool     the tool link's inertial position at the end of such a walk;
//   uniform-tool  the tool position at a uniformly drawn collision-free configuration within
//                 the joint limits (no witness: the RNS distribution is bracket-generating, so
//                 such a goal is reachable when its configuration lies in the start's connected
//                 component of the free space, PHYSICS.md sec. 3; uniform draws may not).
// The walk integrates dq = P_a(q) u (RK4, u piecewise-constant random unit directions), P_a the
// projector onto ker Hbar_a, Hbar_a the columns of Hbar of the arm joints (every joint but the
// declared wheels and other wheel-capable joints, which stay put), inside the joint limits and
// the mission's collision scene with the free-floating base placement. Its attitude change is measured with integrateBaseAttitude and
// must stay below the mission's tolerance (at most 1e-6 rad). Same arguments, same files.
#include <CLI/CLI.hpp>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/random_spacecraft.hpp"
#include "collision/collision_query.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"
#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/urdf_loader.hpp"
#include "planners/mission_planner.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// Joint limits are kept this far away, rad: a goal on a limit would leave the planner no room.
constexpr double kLimitMargin = 0.02;
// A walk that has this many steps in a row refused (limit or collision) is abandoned.
constexpr int kMaxRefusedInRow = 200;
// A direction u is dropped after this many steps per rad of its segment (and a walk after this
// many per rad of its length): |P(q) u| can decay toward zero along the flow, where u turns
// into the row space of Hbar_a, and the walk would stall there.
constexpr double kMaxStepsPerLength = 4.0;
// Walks tried per mission before the mission is given up.
constexpr int kMaxWalks = 20;
// Configurations drawn per uniform-tool mission before it is given up.
constexpr int kMaxUniformDraws = 20000;
// Robot draws tried for a random robot whose zero configuration self-collides.
constexpr int kMaxRobotDraws = 50;
// The witness may change the attitude by at most this much, rad (and never more than the
// mission's tolerance).
constexpr double kWitnessAttitudeMax = 1e-6;
// Goal values are written rounded to 6 decimals (1e-6 rad or m): far below the tolerances
// (0.01 rad, 5 mm), and the files stay readable.
constexpr int kGoalDigits = 6;
// Default mission settings (the brief of the suite).
constexpr double kPaddingM = 0.01;
constexpr double kTimeLimitS = 60.0;
constexpr double kJointTolerance = 0.01;
constexpr double kPositionTolerance = 0.005;

struct Options {
  std::string robot;
  std::string random_robot;  // SEED:DOF
  std::string base_mission;
  std::string out;
  std::string tool;
  int count = 5;
  std::uint64_t seed = 1;
  double walk_length = 6.0;  // rad, joint-space arc length
  double segment = 1.5;      // rad of arc per constant direction
  double step = 0.005;       // RK4 step of the path parameter (|u| = 1), rad
};

enum class Kind { WalkJoints, WalkTool, UniformTool };
const char* kindName(Kind k) {
  return k == Kind::WalkJoints ? "walk-joints" : k == Kind::WalkTool ? "walk-tool" : "uniform-tool";
}

double rounded(double v) {
  // Through the decimal text, so the file shows the short number.
  std::ostringstream os;
  os.precision(kGoalDigits);
  os << std::fixed << v;
  return std::stod(os.str());
}

std::string sci(double v, int digits = 2) {
  std::ostringstream os;
  os.precision(digits);
  os << std::scientific << v;
  return os.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.precision(digits);
  os << std::fixed << v;
  return os.str();
}

// Everything the goals are computed in: the loaded scene of the mission skeleton and the
// moving (arm) joints.
struct Setup {
  ordered_json skeleton;  // the mission without tasks, expect and description
  std::string name;       // prefix of the mission names
  fs::path source;        // where the skeleton would live (paths in it are relative to out)
  Mission mission;
  MissionScene scene;
  std::vector<int> arm;   // joint indices that move; the others keep their start values
  int tool_frame = -1;
  Eigen::VectorXd lower, upper;  // walk and draw bounds of the arm joints (margin applied)
};

// The tool: --tool, else arm_ee, else the frame farthest from its body origin on the deepest
// body (the tip of the longest chain; ties go to the first such frame).
int chooseTool(const RobotModel& model, const std::string& requested, const std::string& file) {
  if (!requested.empty()) {
    if (const auto f = model.findFrame(requested)) return *f;
    throw InputError(file, "--tool", "no link \"" + requested + "\" in robot \"" + model.name() +
                                         "\" (links: " + joinNames(model.frameNames()) + ")");
  }
  if (const auto f = model.findFrame("arm_ee")) return *f;
  const auto depth = [&](int body) {
    int d = 0;
    for (; body != 0; body = model.body(body).parent) ++d;
    return d;
  };
  int best = 0;
  for (int f = 1; f < static_cast<int>(model.frames().size()); ++f) {
    const Frame& a = model.frames()[f];
    const Frame& b = model.frames()[best];
    if (depth(a.body) > depth(b.body) ||
        (depth(a.body) == depth(b.body) && a.X_BF.translation().norm() > b.X_BF.translation().norm()))
      best = f;
  }
  return best;
}

std::string relativeTo(const fs::path& file, const fs::path& dir) {
  return fs::relative(fs::absolute(file), fs::absolute(dir)).generic_string();
}

// A random robot's URDF in OUT/robots/, drawn again until its zero configuration is free of
// self-collision.
fs::path writeRandomRobot(const Options& opt) {
  const auto colon = opt.random_robot.find(':');
  std::uint64_t seed = 0;
  int dof = 0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    seed = std::stoull(opt.random_robot.substr(0, colon));
    dof = std::stoi(opt.random_robot.substr(colon + 1));
  } catch (const std::exception&) {
    throw InputError("", "--random-robot", "\"" + opt.random_robot + "\" is not SEED:DOF (e.g. 3:8)");
  }
  if (dof < 7 || dof > 9) throw InputError("", "--random-robot", "DOF must be 7, 8 or 9, not " + std::to_string(dof));
  const std::string name = "random" + std::to_string(seed) + "-" + std::to_string(dof) + "dof";
  const fs::path file = fs::path(opt.out) / "robots" / (name + ".urdf");
  for (int attempt = 0; attempt < kMaxRobotDraws; ++attempt) {
    const std::string urdf = randomSpacecraftUrdf(name, seed, dof, attempt);
    const RobotModel model = loadUrdfString(urdf, file.string());
    CollisionWorldOptions options;
    options.padding_m = kPaddingM;
    const CollisionWorld world(model, {}, options);
    CollisionWorkspace cws(world);
    if (inCollision(world, cws, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.numJoints()))) continue;
    fs::create_directories(file.parent_path());
    OutputFile(file.string()).commit(urdf);
    return file;
  }
  throw std::runtime_error("no collision-free zero configuration in " + std::to_string(kMaxRobotDraws) +
                           " draws of random robot " + opt.random_robot);
}

// Copies a base mission's robot, start, environment, reaction and limits, with its file paths
// made relative to the output folder; wheels off and no compensators (every arm joint moves).
ordered_json skeletonFromBase(const std::string& base_file, const fs::path& out, std::string& name) {
  std::ifstream in(base_file);
  if (!in) throw InputError(base_file, "", "cannot read the base mission");
  const ordered_json base = ordered_json::parse(in);
  const Mission parsed = parseMissionFile(base_file);  // format check; resolves the paths
  name = parsed.name;
  ordered_json sk;
  sk["rnsplan"] = kMissionFormatVersion;
  sk["name"] = name;
  sk["robot"] = base.at("robot");
  sk["robot"]["urdf"] = relativeTo(parsed.robot.urdf_path, out);
  if (base.contains("start")) sk["start"] = base["start"];
  if (base.contains("environment")) {
    sk["environment"] = base["environment"];
    for (std::size_t i = 0; i < parsed.environment.size(); ++i)
      if (parsed.environment[i].shape == Mission::Obstacle::Shape::Mesh)
        sk["environment"][i]["mesh"]["file"] = relativeTo(parsed.environment[i].mesh_path, out);
  }
  sk["reaction"] = base.contains("reaction") ? base["reaction"] : ordered_json::object();
  sk["reaction"]["wheels"] = "off";
  sk["reaction"].erase("compensators");
  if (!sk["reaction"].contains("attitude_tolerance_rad")) sk["reaction"]["attitude_tolerance_rad"] = 1e-6;
  if (base.contains("limits")) sk["limits"] = base["limits"];
  return sk;
}

// A mission on a bare robot: every wheel-capable joint declared a wheel (idle), zero start,
// no obstacles.
ordered_json skeletonFromRobot(const fs::path& urdf, const fs::path& out, std::string& name) {
  const RobotModel model = loadUrdfFile(urdf.string());
  name = model.name();
  ordered_json wheels = ordered_json::array();
  for (int j = 0; j < model.numJoints(); ++j)
    if (model.isWheelCandidate(j)) wheels.push_back(model.jointName(j));
  ordered_json sk;
  sk["rnsplan"] = kMissionFormatVersion;
  sk["name"] = name;
  sk["robot"] = {{"urdf", relativeTo(urdf, out)}, {"reaction_wheels", wheels}, {"padding_m", kPaddingM}};
  sk["reaction"] = {{"wheels", "off"}, {"attitude_tolerance_rad", 1e-6}};
  return sk;
}

Setup makeSetup(const Options& opt) {
  Setup s;
  const fs::path out(opt.out);
  fs::create_directories(out);
  if (!opt.base_mission.empty()) {
    s.skeleton = skeletonFromBase(opt.base_mission, out, s.name);
  } else {
    const fs::path urdf = opt.random_robot.empty() ? fs::path(opt.robot) : writeRandomRobot(opt);
    s.skeleton = skeletonFromRobot(urdf, out, s.name);
  }
  s.skeleton["planner"] = {{"time_limit_s", kTimeLimitS}, {"seed", 1}};
  s.skeleton["output"] = {{"dt", 0.01}};
  // Parse and load the skeleton with a placeholder task, as the CLI loads a mission: the same
  // validation, collision scene and start check.
  s.source = out / (s.name + ".json");
  const RobotModel probe = loadUrdfFile((out / s.skeleton["robot"]["urdf"].get<std::string>()).string());
  const auto moving = std::find_if(probe.frames().begin(), probe.frames().end(), [](const Frame& f) { return f.body != 0; });
  if (moving == probe.frames().end()) throw InputError(s.source.string(), "", "the robot has no moving link");
  ordered_json doc = s.skeleton;
  doc["tasks"] = ordered_json::array({{{"name", "placeholder"}, {"goal", {{"link", moving->name}, {"xyz", {0, 0, 0}}}}}});
  s.mission = parseMissionJson(nlohmann::json::parse(doc.dump()), s.source.string());
  s.scene = loadMissionScene(s.mission);
  const RobotModel& model = *s.scene.model;
  for (int j = 0; j < model.numJoints(); ++j)
    if (!model.isWheelCandidate(j) &&
        std::find(s.scene.wheels.begin(), s.scene.wheels.end(), j) == s.scene.wheels.end())
      s.arm.push_back(j);
  if (s.arm.size() < 4)
    throw InputError(s.source.string(), "", "the robot has " + std::to_string(s.arm.size()) +
                                                " arm joints: a reactionless walk needs at least 4");
  s.tool_frame = chooseTool(model, opt.tool, s.source.string());
  s.lower.resize(s.arm.size());
  s.upper.resize(s.arm.size());
  for (std::size_t k = 0; k < s.arm.size(); ++k) {
    const Body& b = model.jointBody(s.arm[k]);
    const double q0 = s.scene.q_start(s.arm[k]);
    const bool bounded = std::isfinite(b.lower) && std::isfinite(b.upper);
    s.lower(k) = bounded ? std::min(q0, b.lower + kLimitMargin) : q0 - M_PI;
    s.upper(k) = bounded ? std::max(q0, b.upper - kLimitMargin) : q0 + M_PI;
  }
  return s;
}

// The field of the walk: dq = P_a(q) u on the arm joints (zero on the others), P_a = I - V V^T
// with V the row space of Hbar_a (SVD, rank decided as in rns.hpp).
class ArmField {
 public:
  explicit ArmField(const Setup& s) : s_(s), ws_(*s.scene.model) {}

  Eigen::VectorXd rate(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    angularCoupling(*s_.scene.model, ws_, q);
    Eigen::MatrixXd Hbar_a(3, s_.arm.size());
    for (std::size_t k = 0; k < s_.arm.size(); ++k) Hbar_a.col(k) = ws_.Hbar.col(s_.arm[k]);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Hbar_a, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    int rank = 0;
    while (rank < sv.size() && sv(rank) > kCouplingRankTolerance * sv(0)) ++rank;
    const Eigen::MatrixXd V = svd.matrixV().leftCols(rank);
    const Eigen::VectorXd dq_arm = u - V * (V.transpose() * u);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(q.size());
    for (std::size_t k = 0; k < s_.arm.size(); ++k) dq(s_.arm[k]) = dq_arm(k);
    return dq;
  }

 private:
  const Setup& s_;
  Workspace ws_;
};

// One RK4 step of the walk: the nodes and the field at both ends (the cubic Hermite
// interpolant through them is the path the attitude is integrated along).
struct WalkStep {
  Eigen::VectorXd q0, q1, m0, m1;
};

struct Walk {
  Eigen::VectorXd q_end;
  double length = 0.0;       // sum of |q_{k+1} - q_k|, rad
  int steps = 0, segments = 0, refused = 0, walks = 0;
  double attitude_max = 0.0;  // largest rotation from the start attitude along the walk, rad
};

bool withinBounds(const Setup& s, const Eigen::VectorXd& q) {
  for (std::size_t k = 0; k < s.arm.size(); ++k)
    if (q(s.arm[k]) < s.lower(k) || q(s.arm[k]) > s.upper(k)) return false;
  return true;
}

FreeFloatingBase startBase(const Setup& s) {
  return FreeFloatingBase{s.scene.X_IB_start.linear(), s.scene.r_IG};
}

// Base attitude along the walk's steps (integrateBaseAttitude over each step's Hermite cubic);
// the largest rotation from the start attitude.
double witnessAttitude(const Setup& s, const std::vector<WalkStep>& steps, double h) {
  Workspace ws(*s.scene.model);
  const Eigen::Quaterniond start(s.scene.X_IB_start.linear());
  Eigen::Quaterniond att = start;
  double worst = 0.0;
  for (const WalkStep& st : steps) {
    const JointPath cubic = [&](double t_s, Eigen::VectorXd& q, Eigen::VectorXd& dq) {
      const double t = t_s / h, t2 = t * t, t3 = t2 * t;
      q = (2 * t3 - 3 * t2 + 1) * st.q0 + (t3 - 2 * t2 + t) * h * st.m0 + (-2 * t3 + 3 * t2) * st.q1 +
          (t3 - t2) * h * st.m1;
      dq = ((6 * t2 - 6 * t) * st.q0 + (-6 * t2 + 6 * t) * st.q1) / h + (3 * t2 - 4 * t + 1) * st.m0 +
           (3 * t2 - 2 * t) * st.m1;
    };
    att = integrateBaseAttitude(*s.scene.model, ws, cubic, 0.0, h, 2, att);
    worst = std::max(worst, Eigen::AngleAxisd(start.inverse() * att).angle());
  }
  return worst;
}

Eigen::VectorXd randomDirection(Rng& rng, int n) {
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u(i) = rng.normal();
  return u.normalized();
}

// Why walks were given up.
struct WalkFailures {
  int boxed_in = 0;  // kMaxRefusedInRow steps in a row hit a limit or a collision
  int stalled = 0;   // kMaxStepsPerLength steps per rad of walk did not make its length
  int attitude = 0;  // the witness attitude change exceeded the limit
  double worst_attitude = 0.0;
};

// A random reactionless walk from the start within bounds and free of collision, whose
// witness attitude stays below `attitude_limit`; nullopt after kMaxWalks tries.
std::optional<Walk> randomWalk(const Setup& s, const Options& opt, Rng& rng, double attitude_limit,
                               WalkFailures& failures) {
  const CollisionWorld& world = *s.scene.world;
  CollisionWorkspace cws(world);
  ArmField field(s);
  const FreeFloatingBase base = startBase(s);
  const double h = opt.step;
  int refused_total = 0;
  for (int w = 1; w <= kMaxWalks; ++w) {
    Walk walk;
    std::vector<WalkStep> steps;
    Eigen::VectorXd q = s.scene.q_start, u;
    double segment_left = 0.0, segment_steps_left = 0.0;
    int refused_in_row = 0;
    const double max_steps = kMaxStepsPerLength * opt.walk_length / h;
    while (walk.length < opt.walk_length && refused_in_row < kMaxRefusedInRow && steps.size() < max_steps) {
      if (segment_left <= 0.0 || segment_steps_left <= 0.0) {
        u = randomDirection(rng, static_cast<int>(s.arm.size()));
        segment_left = opt.segment;
        segment_steps_left = kMaxStepsPerLength * opt.segment / h;
        ++walk.segments;
      }
      const Eigen::VectorXd k1 = field.rate(q, u);
      const Eigen::VectorXd k2 = field.rate(q + 0.5 * h * k1, u);
      const Eigen::VectorXd k3 = field.rate(q + 0.5 * h * k2, u);
      const Eigen::VectorXd k4 = field.rate(q + h * k3, u);
      const Eigen::VectorXd q1 = q + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (!withinBounds(s, q1) || inCollision(world, cws, base, q1)) {
        ++walk.refused;
        ++refused_in_row;
        segment_left = 0.0;  // turn: a new direction
        continue;
      }
      refused_in_row = 0;
      steps.push_back(WalkStep{q, q1, k1, field.rate(q1, u)});
      walk.length += (q1 - q).norm();
      segment_left -= (q1 - q).norm();
      --segment_steps_left;
      q = q1;
    }
    refused_total += walk.refused;
    if (walk.length < opt.walk_length) {  // boxed in or stalled: start again
      ++(refused_in_row == kMaxRefusedInRow ? failures.boxed_in : failures.stalled);
      continue;
    }
    walk.attitude_max = witnessAttitude(s, steps, h);
    if (walk.attitude_max > attitude_limit) {
      ++failures.attitude;
      failures.worst_attitude = std::max(failures.worst_attitude, walk.attitude_max);
      continue;
    }
    walk.q_end = q;
    walk.steps = static_cast<int>(steps.size());
    walk.refused = refused_total;
    walk.walks = w;
    return walk;
  }
  return std::nullopt;
}

// Tool origin in the inertial frame at q, the base at the start attitude and placed by the
// fixed-CoM rule.
Eigen::Vector3d toolPosition(const Setup& s, const Eigen::VectorXd& q) {
  const RobotModel& model = *s.scene.model;
  Workspace ws(model);
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  const Eigen::Matrix3d R_IB = s.scene.X_IB_start.linear();
  const Eigen::Vector3d p_IB = basePositionForCom(ws, R_IB, s.scene.r_IG);
  return R_IB * framePoseInBase(model, ws, s.tool_frame).translation() + p_IB;
}

// A configuration drawn uniformly within the bounds (the non-arm joints at their start values),
// free of collision; nullopt after kMaxUniformDraws draws. draws = how many it took.
std::optional<Eigen::VectorXd> uniformConfiguration(const Setup& s, Rng& rng, int& draws) {
  const CollisionWorld& world = *s.scene.world;
  CollisionWorkspace cws(world);
  const FreeFloatingBase base = startBase(s);
  Eigen::VectorXd q = s.scene.q_start;
  for (draws = 1; draws <= kMaxUniformDraws; ++draws) {
    for (std::size_t k = 0; k < s.arm.size(); ++k) q(s.arm[k]) = rng.uniform(s.lower(k), s.upper(k));
    if (!inCollision(world, cws, base, q)) return q;
  }
  return std::nullopt;
}

ordered_json xyzJson(const Eigen::Vector3d& p) { return {rounded(p.x()), rounded(p.y()), rounded(p.z())}; }

// Writes one mission; returns its one-line statistics (key=value), or an empty string when no
// goal could be made (the reason goes to stderr).
std::string makeMission(const Setup& s, const Options& opt, Kind kind, int index) {
  const RobotModel& model = *s.scene.model;
  std::seed_seq seeds{static_cast<std::uint32_t>(opt.seed), static_cast<std::uint32_t>(opt.seed >> 32),
                      static_cast<std::uint32_t>(kind), static_cast<std::uint32_t>(index)};
  Rng rng(seeds);
  const std::string name = s.name + "-" + kindName(kind) + "-" + std::to_string(index);
  const double attitude_tol = s.mission.reaction.attitude_tolerance_rad;
  const std::string tool = model.frames()[s.tool_frame].name;
  const Eigen::Vector3d tool_start = toolPosition(s, s.scene.q_start);

  ordered_json task;
  std::ostringstream description, stats;
  description << "Reachable by construction (rnsplan_make_missions, seed " << opt.seed << ", " << kindName(kind)
              << " #" << index << "): ";
  stats << "mission=" << name << " kind=" << kindName(kind);
  Eigen::VectorXd q_goal;
  if (kind == Kind::UniformTool) {
    int draws = 0;
    const auto q = uniformConfiguration(s, rng, draws);
    if (!q) {
      std::cerr << name << ": no collision-free configuration in " << kMaxUniformDraws << " uniform draws\n";
      return "";
    }
    q_goal = *q;
    description << "goal = position of " << tool << " at a collision-free configuration drawn uniformly within the "
                << "joint limits (draw " << draws << "), no reactionless witness";
    stats << " draws=" << draws;
  } else {
    WalkFailures failures;
    const auto walk = randomWalk(s, opt, rng, std::min(kWitnessAttitudeMax, attitude_tol), failures);
    if (!walk) {
      std::cerr << name << ": no collision-free reactionless walk of " << opt.walk_length << " rad within the limits in "
                << kMaxWalks << " tries (" << failures.boxed_in << " boxed in by limits and collisions, " << failures.stalled << " stalled, "
                << failures.attitude << " with an attitude change above the limit, worst "
                << sci(failures.worst_attitude) << " rad)\n";
      return "";
    }
    q_goal = walk->q_end;
    description << "goal = " << (kind == Kind::WalkJoints ? "all arm joints" : "position of " + tool)
                << " at the end of a random strictly reactionless walk from the start (dq = P(q) u, "
                << walk->segments << " random directions, " << walk->steps << " RK4 steps of " << opt.step
                << ", length " << fixed(walk->length, 2) << " rad, walk " << walk->walks
                << "); witness attitude change " << sci(walk->attitude_max) << " rad";
    stats << " length_rad=" << fixed(walk->length, 3) << " steps=" << walk->steps << " segments=" << walk->segments
          << " refused=" << walk->refused << " walks=" << walk->walks << " attitude_rad=" << sci(walk->attitude_max);
  }
  double joint_change = 0.0;
  for (int j : s.arm) joint_change = std::max(joint_change, std::abs(q_goal(j) - s.scene.q_start(j)));
  const Eigen::Vector3d tool_goal = toolPosition(s, q_goal);
  stats << " joint_change_rad=" << fixed(joint_change, 3) << " tool_move_m=" << fixed((tool_goal - tool_start).norm(), 3);

  if (kind == Kind::WalkJoints) {
    ordered_json joints = ordered_json::object();
    for (int j : s.arm) joints[model.jointName(j)] = rounded(q_goal(j));
    task = {{"name", "reach"}, {"goal", {{"joints", joints}}}, {"tolerance", {{"joint_rad", kJointTolerance}}}};
    description << "; largest joint change " << fixed(joint_change, 3) << " rad";
  } else {
    task = {{"name", "reach"},
            {"goal", {{"link", tool}, {"xyz", xyzJson(tool_goal)}}},
            {"tolerance", {{"position_m", kPositionTolerance}}}};
    description << "; the tool moves " << fixed((tool_goal - tool_start).norm(), 3) << " m";
  }
  description << ".";

  // Keys in the order of SPEC.md's example.
  ordered_json doc;
  for (const char* key : {"rnsplan", "name", "description", "robot", "start", "environment", "tasks", "reaction",
                          "limits", "planner", "output"}) {
    if (s.skeleton.contains(key)) doc[key] = s.skeleton[key];
    if (std::string(key) == "description") doc[key] = description.str();
    if (std::string(key) == "tasks") doc[key] = ordered_json::array({task});
  }
  doc["name"] = name;
  doc["expect"] = {{"solved", true}, {"attitude_error_rad_max", attitude_tol}};
  const fs::path file = fs::path(opt.out) / (name + ".json");
  OutputFile(file.string()).commit(doc.dump(2) + "\n");
  // The written file must load as the CLI loads it (format, names, limits, start state).
  loadMissionScene(parseMissionFile(file.string()));
  return stats.str();
}

int run(const Options& opt) {
  const Setup s = makeSetup(opt);
  int made = 0, wanted = 0;
  for (Kind kind : {Kind::WalkJoints, Kind::WalkTool, Kind::UniformTool})
    for (int k = 1; k <= opt.count; ++k) {
      ++wanted;
      const std::string line = makeMission(s, opt, kind, k);
      if (line.empty()) continue;
      ++made;
      std::cout << line << "\n" << std::flush;
    }
  std::cerr << s.name << ": " << made << " of " << wanted << " missions written to " << opt.out << "\n";
  return made == wanted ? 0 : 1;
}

}  // namespace
}  // namespace rnsplan::bench

int main(int argc, char** argv) {
  using rnsplan::bench::Options;
  Options opt;
  CLI::App app{"rnsplan_make_missions - writes missions whose goals are reachable by construction\n"
               "(walk-joints, walk-tool: the end of a random reactionless walk; uniform-tool: a uniformly\n"
               "drawn collision-free configuration). Prints one line of statistics per mission."};
  auto* robot = app.add_option("--robot", opt.robot, "robot URDF (zero start, no obstacles, wheels idle)");
  auto* random = app.add_option("--random-robot", opt.random_robot,
                                "SEED:DOF: write a random 7-9-DOF spacecraft URDF to OUT/robots/ and use it");
  auto* base = app.add_option("--base-mission", opt.base_mission,
                              "take robot, start, environment, reaction (wheels off) and limits from this mission");
  robot->excludes(random)->excludes(base);
  random->excludes(base);
  app.add_option("--out", opt.out, "output folder (missions; robots/ for random robots)")->required();
  app.add_option("--count", opt.count, "missions per kind (default 5)")->check(CLI::PositiveNumber);
  app.add_option("--seed", opt.seed, "seed of the goals (and of nothing else; default 1)");
  app.add_option("--tool", opt.tool, "tool link (default arm_ee, else the tip of the longest chain)");
  app.add_option("--walk-length", opt.walk_length, "joint-space length of a walk, rad (default 6)")
      ->check(CLI::PositiveNumber);
  app.add_option("--segment", opt.segment, "length of a walk's constant-direction pieces, rad (default 1.5)")
      ->check(CLI::PositiveNumber);
  app.add_option("--step", opt.step, "RK4 step of a walk, rad (default 0.005)")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
    if (opt.robot.empty() && opt.random_robot.empty() && opt.base_mission.empty())
      throw CLI::RequiredError("one of --robot, --random-robot, --base-mission");
    return rnsplan::bench::run(opt);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const rnsplan::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const rnsplan::EnvironmentError& e) {  // an output file that cannot be written
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
