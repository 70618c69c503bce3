// Mission format 1: JSON -> Mission with one-line InputErrors naming the JSON pointer, and the
// check of a mission against its robot. Mirrors share/mission.schema.json; the schema cannot say
// what only the parser checks (finite numbers, unique names, duplicate keys, files that exist).
#include "mission/mission.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "model/limits.hpp"
#include "model/robot_model.hpp"
#include "model/urdf_loader.hpp"

namespace rnsplan {

using nlohmann::json;
namespace fs = std::filesystem;

Eigen::Isometry3d poseToIsometry(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

const char* toString(WheelMode mode) {
  switch (mode) {
    case WheelMode::Off: return "off";
    case WheelMode::Assist: return "assist";
    case WheelMode::Only: return "only";
  }
  return "?";
}

const char* toString(PlannerAlgorithm algorithm) {
  switch (algorithm) {
    case PlannerAlgorithm::Rrt: return "rrt";
    case PlannerAlgorithm::Sst: return "sst";
    case PlannerAlgorithm::Kpiece: return "kpiece";
    case PlannerAlgorithm::Est: return "est";
    case PlannerAlgorithm::Pdst: return "pdst";
    case PlannerAlgorithm::RrtConnect: return "rrtconnect";
  }
  return "?";
}

namespace {

// --- message helpers ------------------------------------------------------------------------

// `s` cut to at most `max` bytes (at a UTF-8 character boundary) with "..." when longer: what the
// user wrote may be megabytes long, and a message is one line.
std::string shorten(const std::string& s, std::size_t max) {
  if (s.size() <= max) return s;
  std::size_t cut = max - 3;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "...";
}

// A name or value as written, quoted and at most 80 characters long.
std::string quote(const std::string& s) { return "\"" + shorten(s, 80) + "\""; }
// A path, quoted and complete.
std::string quotePath(const std::string& s) { return "\"" + s + "\""; }

std::string number(double v) {
  std::ostringstream o;
  o << std::setprecision(12) << v;
  return o.str();
}

// RFC 6901 escaping of one reference token.
std::string escapeToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string child(const std::string& pointer, const std::string& key) {
  return pointer + "/" + escapeToken(key);
}
std::string child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

// What the user wrote, short and on one line, for "got ..." in messages.
std::string describe(const json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  const std::string text = shorten(j.dump(), 40);
  switch (j.type()) {
    case json::value_t::string: return "the string " + text;
    case json::value_t::boolean: return "the boolean " + text;
    case json::value_t::null: return "null";
    default: return "the number " + text;
  }
}

// Levenshtein distance: single-character insertions, deletions and substitutions.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const std::size_t up = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diagonal + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "did you mean "x"? " when exactly one valid name is the closest and close enough to be a typo
// of the given one (a third of its letters), else "": arm_j9 suggests none of arm_j1, arm_j2.
std::string suggestion(const std::string& given, const std::vector<std::string>& valid) {
  const std::string* best = nullptr;
  bool tie = false;
  std::size_t best_distance = std::max<std::size_t>(1, given.size() / 3) + 1;
  for (const std::string& v : valid) {
    const std::size_t d = editDistance(given, v);
    if (d < best_distance) best = &v, best_distance = d, tie = false;
    else if (d == best_distance && best) tie = true;
  }
  return best && !tie ? "did you mean " + quote(*best) + "? " : "";
}

// Names that must be unique in a list: the index of a name's first use, by hashing, so that a
// list of 100 000 obstacles or tasks costs no more than reading it.
class FirstUse {
 public:
  // The index of the earlier entry named `name`; none when this is its first use, at `index`.
  std::optional<std::size_t> earlier(const std::string& name, std::size_t index) {
    const auto [it, inserted] = first_.emplace(name, index);
    if (inserted) return std::nullopt;
    return it->second;
  }

 private:
  std::unordered_map<std::string, std::size_t> first_;
};

// --- typed readers: each checks one JSON value and names its pointer on failure --------------

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw InputError(file_, pointer, what);
  }

  // An object whose keys all come from `allowed`.
  void object(const json& j, const std::string& pointer,
              std::initializer_list<const char*> allowed) const {
    if (!j.is_object()) fail(pointer, "expected an object, got " + describe(j));
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto& item : j.items())
      if (std::find(names.begin(), names.end(), item.key()) == names.end())
        fail(child(pointer, item.key()), "unknown key " + quote(item.key()) + " (" +
                                             suggestion(item.key(), names) +
                                             "allowed keys: " + joinNames(names) + ")");
  }

  static const json* find(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const json& require(const json& object, const std::string& pointer, const char* key,
                      const std::string& hint) const {
    const json* j = find(object, key);
    if (!j) fail(pointer, "missing required key " + quote(key) + " (" + hint + ")");
    return *j;
  }

  double finite(const json& j, const std::string& pointer, const std::string& unit) const {
    if (!j.is_number()) fail(pointer, "expected a number (" + unit + "), got " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v))
      fail(pointer, "expected a finite number (" + unit +
                        "), got one too large for a double (" + number(v) + ")");
    return v;
  }

  // A finite number within `range` (model/limits.hpp); outside, the message gives the value,
  // the range and its reason.
  double inRange(const json& j, const std::string& pointer, const NumberRange& range) const {
    const double v = finite(j, pointer, range.unit);
    if (!range.contains(v)) fail(pointer, outOfRange(v, range));
    return v;
  }

  double positive(const json& j, const std::string& pointer, const std::string& unit) const {
    const double v = finite(j, pointer, unit);
    if (!(v > 0)) fail(pointer, "must be positive (" + unit + "), got " + number(v));
    return v;
  }

  double nonNegative(const json& j, const std::string& pointer, const std::string& unit) const {
    const double v = finite(j, pointer, unit);
    if (v < 0) fail(pointer, "must not be negative (" + unit + "), got " + number(v));
    return v;
  }

  // Integer-valued numbers in [lo, hi]; 3.0 counts as an integer, as in JSON Schema.
  std::uint64_t integer(const json& j, const std::string& pointer, std::uint64_t lo,
                        std::uint64_t hi) const {
    const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (j.is_number_integer()) {  // signed or unsigned
      if (!j.is_number_unsigned() && j.get<std::int64_t>() < 0)
        fail(pointer, "expected " + range + ", got " + j.dump());
      const std::uint64_t v = j.get<std::uint64_t>();
      if (v < lo || v > hi) fail(pointer, "expected " + range + ", got " + std::to_string(v));
      return v;
    }
    if (j.is_number_float()) {
      const double v = j.get<double>();
      if (!(std::isfinite(v) && v == std::floor(v)))
        fail(pointer, "expected " + range + ", got " + number(v));
      if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
        fail(pointer, "expected " + range + ", got " + number(v));
      return static_cast<std::uint64_t>(v);
    }
    fail(pointer, "expected " + range + ", got " + describe(j));
  }

  bool boolean(const json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "expected true or false, got " + describe(j));
    return j.get<bool>();
  }

  std::string string(const json& j, const std::string& pointer, const std::string& what) const {
    if (!j.is_string()) fail(pointer, "expected a string (" + what + "), got " + describe(j));
    std::string s = j.get<std::string>();
    if (s.empty()) fail(pointer, "must not be empty (" + what + ")");
    return s;
  }

  // One of `choices`, returned as its index.
  std::size_t choice(const json& j, const std::string& pointer,
                     const std::vector<std::string>& choices) const {
    const std::string allowed = "one of " + joinNames(choices);
    if (!j.is_string()) fail(pointer, "expected a string, " + allowed + ", got " + describe(j));
    const std::string s = j.get<std::string>();
    const auto it = std::find(choices.begin(), choices.end(), s);
    if (it == choices.end())
      fail(pointer, quote(s) + " is not allowed (" + suggestion(s, choices) + "expected " + allowed + ")");
    return static_cast<std::size_t>(it - choices.begin());
  }

  // Three numbers, each within `range`; `what` says what they are ("full edge lengths").
  Eigen::Vector3d vector3(const json& j, const std::string& pointer, const std::string& what,
                          const NumberRange& range) const {
    const std::string unit = what + (range.unit[0] ? std::string(", ") + range.unit : "");
    if (!j.is_array() || j.size() != 3)
      fail(pointer, "expected an array of 3 numbers (" + unit + "), got " + describe(j) +
                        (j.is_array() ? " of " + std::to_string(j.size()) : ""));
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = inRange(j[i], child(pointer, i), range);
    return v;
  }

  // A list of distinct non-empty names; `item` says what one is ("joint name").
  std::vector<std::string> names(const json& j, const std::string& pointer, const std::string& item,
                                 bool non_empty) const {
    if (!j.is_array()) fail(pointer, "expected an array of " + item + "s, got " + describe(j));
    if (non_empty && j.empty()) fail(pointer, "must list at least one " + item);
    std::vector<std::string> out;
    FirstUse first;
    for (std::size_t i = 0; i < j.size(); ++i) {
      std::string s = string(j[i], child(pointer, i), item);
      if (first.earlier(s, i)) fail(child(pointer, i), quote(s) + " is listed twice");
      out.push_back(std::move(s));
    }
    return out;
  }

  JointValues joints(const json& j, const std::string& pointer, bool non_empty) const {
    if (!j.is_object())
      fail(pointer, "expected an object of joint name -> position (rad, m for prismatic joints), got " +
                        describe(j));
    if (non_empty && j.empty()) fail(pointer, "must name at least one joint");
    JointValues out;
    for (const auto& item : j.items()) {
      if (item.key().empty()) fail(child(pointer, item.key()), "a joint name must not be empty");
      out[item.key()] = inRange(item.value(), child(pointer, item.key()), limits::kJointPosition);
    }
    return out;
  }

  Eigen::Vector3d rpy(const json& j, const std::string& pointer) const {
    return vector3(j, pointer, "roll-pitch-yaw about fixed x, y, z", limits::kAngle);
  }

  Pose pose(const json& j, const std::string& pointer) const {
    object(j, pointer, {"xyz", "rpy"});
    Pose p;
    if (const json* v = find(j, "xyz")) p.xyz = vector3(*v, child(pointer, "xyz"), "position", limits::kCoordinate);
    if (const json* v = find(j, "rpy")) p.rpy = rpy(*v, child(pointer, "rpy"));
    return p;
  }

  // `written` relative to the mission file's directory, which must name an existing file.
  std::string existingFile(const std::string& written, const std::string& pointer,
                           const std::string& what) const {
    const fs::path resolved = (fs::path(file_).parent_path() / written).lexically_normal();
    std::error_code ec;
    const fs::file_status status = fs::status(resolved, ec);
    if (fs::is_directory(status))
      fail(pointer, what + " " + quotePath(written) + " is a folder (" + quotePath(resolved.string()) + "); expected a file");
    if (fs::exists(status) && !fs::is_regular_file(status))
      fail(pointer, what + " " + quotePath(written) + " is not a regular file (a device, FIFO or socket)");
    if (!fs::is_regular_file(status))
      fail(pointer, what + " " + quotePath(written) + " not found (looked for " +
                        quotePath(resolved.string()) + "; paths are relative to the mission file)");
    return resolved.string();
  }

 private:
  std::string file_;
};

// --- the sections of a mission ------------------------------------------------------------

Mission::Robot parseRobot(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"urdf", "srdf", "reaction_wheels", "disabled_collisions", "locked_joints", "padding_m"});
  Mission::Robot robot;
  const json& urdf = r.require(j, p, "urdf", "the robot's URDF file, relative to the mission file");
  robot.urdf = r.string(urdf, child(p, "urdf"), "URDF file path, relative to the mission file");
  robot.urdf_path = r.existingFile(robot.urdf, child(p, "urdf"), "URDF file");
  if (const json* v = Reader::find(j, "srdf"))
    robot.srdf_path = r.existingFile(r.string(*v, child(p, "srdf"), "SRDF file path, relative to the mission file"),
                                     child(p, "srdf"), "SRDF file");
  if (const json* v = Reader::find(j, "reaction_wheels"))
    robot.reaction_wheels = r.names(*v, child(p, "reaction_wheels"), "joint name", false);
  if (const json* v = Reader::find(j, "disabled_collisions")) {
    const std::string pd = child(p, "disabled_collisions");
    if (!v->is_array()) r.fail(pd, "expected an array of [link, link] pairs, got " + describe(*v));
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& pair = (*v)[i];
      const std::string pi = child(pd, i);
      if (!pair.is_array() || pair.size() != 2)
        r.fail(pi, "expected a pair of link names [\"a\", \"b\"], got " + describe(pair));
      robot.disabled_collisions.emplace_back(r.string(pair[0], child(pi, 0), "link name"),
                                             r.string(pair[1], child(pi, 1), "link name"));
    }
  }
  if (const json* v = Reader::find(j, "locked_joints"))
    robot.locked_joints = r.joints(*v, child(p, "locked_joints"), false);
  if (const json* v = Reader::find(j, "padding_m")) {
    robot.padding_m = r.nonNegative(*v, child(p, "padding_m"), "m");
    if (robot.padding_m != 0.0 && !limits::kPadding.contains(robot.padding_m))
      r.fail(child(p, "padding_m"), outOfRange(robot.padding_m, limits::kPadding));
  }
  return robot;
}

Mission::Start parseStart(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"joints", "base_pose"});
  Mission::Start start;
  if (const json* v = Reader::find(j, "joints")) start.joints = r.joints(*v, child(p, "joints"), false);
  if (const json* v = Reader::find(j, "base_pose")) start.base_pose = r.pose(*v, child(p, "base_pose"));
  return start;
}

Mission::Obstacle parseObstacle(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"name", "box", "sphere", "cylinder", "mesh", "pose"});
  Mission::Obstacle o;
  o.name = r.string(r.require(j, p, "name", "the obstacle's name"), child(p, "name"), "obstacle name");
  std::vector<std::string> shapes;
  for (const char* key : {"box", "sphere", "cylinder", "mesh"})
    if (Reader::find(j, key)) shapes.emplace_back(key);
  if (shapes.size() != 1)
    r.fail(p, (shapes.empty() ? std::string("no shape") : "several shapes (" + joinNames(shapes) + ")") +
                  "; give exactly one of box [x, y, z], sphere radius, cylinder {radius, length}, "
                  "mesh {file, scale}");
  const std::string ps = child(p, shapes[0]);
  const json& s = *Reader::find(j, shapes[0].c_str());
  if (shapes[0] == "box") {
    o.shape = Mission::Obstacle::Shape::Box;
    o.box_size = r.vector3(s, ps, "full edge lengths", limits::kShapeLength);
  } else if (shapes[0] == "sphere") {
    o.shape = Mission::Obstacle::Shape::Sphere;
    o.radius = r.inRange(s, ps, limits::kShapeLength);
  } else if (shapes[0] == "cylinder") {
    o.shape = Mission::Obstacle::Shape::Cylinder;
    r.object(s, ps, {"radius", "length"});
    o.radius = r.inRange(r.require(s, ps, "radius", "m"), child(ps, "radius"), limits::kShapeLength);
    o.length = r.inRange(r.require(s, ps, "length", "m, along the local z axis"), child(ps, "length"),
                         limits::kShapeLength);
  } else {
    o.shape = Mission::Obstacle::Shape::Mesh;
    r.object(s, ps, {"file", "scale"});
    const std::string pf = child(ps, "file");
    const std::string file = r.string(r.require(s, ps, "file", "mesh file, relative to the mission file"),
                                      pf, "mesh file path, relative to the mission file");
    o.mesh_path = r.existingFile(file, pf, "mesh file");
    if (const json* v = Reader::find(s, "scale")) o.mesh_scale = r.vector3(*v, child(ps, "scale"), "factors", limits::kMeshScale);
  }
  if (const json* v = Reader::find(j, "pose")) o.pose = r.pose(*v, child(p, "pose"));
  return o;
}

Mission::Task parseTask(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"name", "goal", "tolerance"});
  Mission::Task task;
  task.name = r.string(r.require(j, p, "name", "the task's name"), child(p, "name"), "task name");

  const std::string pg = child(p, "goal");
  const json& g = r.require(j, p, "goal", "either {\"joints\": {...}} or {\"link\": ..., \"xyz\": [...]}");
  r.object(g, pg, {"joints", "link", "xyz", "rpy"});
  const json* joints = Reader::find(g, "joints");
  const json* link = Reader::find(g, "link");
  if (joints && link) r.fail(pg, "gives both \"joints\" and \"link\"; a goal is one or the other");
  if (joints) {
    for (const char* key : {"xyz", "rpy"})
      if (Reader::find(g, key))
        r.fail(child(pg, key), quote(key) + " belongs to a link goal; this goal gives \"joints\"");
    task.goal = Mission::JointGoal{r.joints(*joints, child(pg, "joints"), true)};
  } else if (link) {
    Mission::LinkGoal goal;
    goal.link = r.string(*link, child(pg, "link"), "link name");
    goal.xyz = r.vector3(r.require(g, pg, "xyz", "the link origin's goal position, m"), child(pg, "xyz"),
                         "position", limits::kCoordinate);
    if (const json* v = Reader::find(g, "rpy")) goal.rpy = r.rpy(*v, child(pg, "rpy"));
    task.goal = goal;
  } else {
    r.fail(pg, "missing required key \"joints\" or \"link\" (a goal gives joint positions, or a link "
               "with xyz and optionally rpy)");
  }

  if (const json* t = Reader::find(j, "tolerance")) {
    const std::string pt = child(p, "tolerance");
    r.object(*t, pt, {"position_m", "orientation_rad", "joint_rad"});
    if (const json* v = Reader::find(*t, "position_m"))
      task.tolerance.position_m = r.positive(*v, child(pt, "position_m"), "m");
    if (const json* v = Reader::find(*t, "orientation_rad"))
      task.tolerance.orientation_rad = r.positive(*v, child(pt, "orientation_rad"), "rad");
    if (const json* v = Reader::find(*t, "joint_rad"))
      task.tolerance.joint_rad = r.positive(*v, child(pt, "joint_rad"), "rad, m for prismatic joints");
  }
  return task;
}

Mission::Reaction parseReaction(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"wheels", "attitude_tolerance_rad", "compensators"});
  Mission::Reaction reaction;
  if (const json* v = Reader::find(j, "wheels"))
    reaction.wheels = static_cast<WheelMode>(r.choice(*v, child(p, "wheels"), {"off", "assist", "only"}));
  if (const json* v = Reader::find(j, "attitude_tolerance_rad"))
    reaction.attitude_tolerance_rad = r.positive(*v, child(p, "attitude_tolerance_rad"), "rad");
  if (const json* v = Reader::find(j, "compensators"))
    reaction.compensators = r.names(*v, child(p, "compensators"), "joint name", true);
  return reaction;
}

Mission::Limits parseLimits(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"joint_velocity_scale", "joint_acceleration_rad_s2", "joint_jerk_rad_s3"});
  Mission::Limits out;
  if (const json* v = Reader::find(j, "joint_velocity_scale"))
    out.joint_velocity_scale = r.inRange(*v, child(p, "joint_velocity_scale"), limits::kVelocityScale);
  if (const json* v = Reader::find(j, "joint_acceleration_rad_s2"))
    out.joint_acceleration_rad_s2 = r.inRange(*v, child(p, "joint_acceleration_rad_s2"), limits::kJointAcceleration);
  if (const json* v = Reader::find(j, "joint_jerk_rad_s3")) {
    out.joint_jerk_rad_s3 = r.inRange(*v, child(p, "joint_jerk_rad_s3"), limits::kJointJerk);
    out.jerk_explicit = true;
  }
  return out;
}

Mission::Planner parsePlanner(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"algorithm", "time_limit_s", "seed", "max_propagations"});
  Mission::Planner planner;
  if (const json* v = Reader::find(j, "algorithm"))
    planner.algorithm = static_cast<PlannerAlgorithm>(
        r.choice(*v, child(p, "algorithm"), {"rrt", "sst", "kpiece", "est", "pdst", "rrtconnect"}));
  if (const json* v = Reader::find(j, "time_limit_s"))
    planner.time_limit_s = r.positive(*v, child(p, "time_limit_s"), "s");
  if (const json* v = Reader::find(j, "seed"))
    planner.seed = static_cast<std::uint32_t>(
        r.integer(*v, child(p, "seed"), 0, std::numeric_limits<std::uint32_t>::max()));
  // 2^53 - 1: the largest integer every JSON reader holds exactly.
  if (const json* v = Reader::find(j, "max_propagations"))
    planner.max_propagations = r.integer(*v, child(p, "max_propagations"), 1, (std::uint64_t{1} << 53) - 1);
  return planner;
}

// /base: {"flexible": {"coordinates": [...], "stiffness": [...], "damping": [...]}}.
Mission::FlexibleBase parseBase(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"flexible"});
  const std::string pf = child(p, "flexible");
  const json& f = r.require(j, p, "flexible", "{\"coordinates\": [...], \"stiffness\": [...], \"damping\": [...]}");
  r.object(f, pf, {"coordinates", "stiffness", "damping"});
  Mission::FlexibleBase base;
  const std::string pc = child(pf, "coordinates");
  base.coordinates = r.names(r.require(f, pf, "coordinates", "base coordinates on springs, e.g. [\"roll\", \"pitch\"]"),
                             pc, "base coordinate", true);
  const std::vector<std::string> allowed{"x", "y", "z", "roll", "pitch", "yaw"};
  for (std::size_t i = 0; i < base.coordinates.size(); ++i) r.choice(json(base.coordinates[i]), child(pc, i), allowed);
  const auto numbers = [&](const char* key, const NumberRange& range, std::vector<double>& out) {
    const std::string pk = child(pf, key);
    const json& v = r.require(f, pf, key, std::string("one number per coordinate, ") + range.unit);
    if (!v.is_array() || v.size() != base.coordinates.size())
      r.fail(pk, "expected an array of " + std::to_string(base.coordinates.size()) + " numbers (" + range.unit +
                     "), one per coordinate, got " + describe(v) + (v.is_array() ? " of " + std::to_string(v.size()) : ""));
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(r.inRange(v[i], child(pk, i), range));
  };
  numbers("stiffness", limits::kBaseStiffness, base.stiffness);
  numbers("damping", limits::kBaseDamping, base.damping);
  return base;
}

Mission::Control parseControl(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"compensators", "motion", "gains", "compensating_rate", "compensating_feedback",
                  "return_s", "duration_s", "step_s", "phases_s",
                  "model_error", "condition_warning"});
  Mission::Control c;
  c.compensators = r.names(r.require(j, p, "compensators", "the joints that null the base reaction"),
                           child(p, "compensators"), "joint name", true);
  const std::string pm = child(p, "motion");
  const json& m = r.require(j, p, "motion", "{\"spline\": {\"joints\": {...}, \"duration_s\": T}} or {\"csv\": FILE}");
  r.object(m, pm, {"spline", "csv", "start_s"});
  const json* spline = Reader::find(m, "spline");
  const json* csv = Reader::find(m, "csv");
  if (!spline == !csv) r.fail(pm, "give exactly one of \"spline\" (a cubic of some driven joints) and \"csv\" (a trajectory CSV)");
  if (csv) {
    c.motion_csv_path = r.existingFile(r.string(*csv, child(pm, "csv"), "trajectory CSV, relative to the mission file"),
                                       child(pm, "csv"), "trajectory CSV");
    if (const json* v = Reader::find(m, "start_s")) c.motion_start_s = r.nonNegative(*v, child(pm, "start_s"), "s");
  } else {
    if (Reader::find(m, "start_s")) r.fail(child(pm, "start_s"), "a spline's start goes in /control/motion/spline/start_s");
    const std::string ps = child(pm, "spline");
    r.object(*spline, ps, {"joints", "start_s", "duration_s"});
    c.motion = r.joints(r.require(*spline, ps, "joints", "joint -> displacement, rad (m)"), child(ps, "joints"), true);
    if (const json* v = Reader::find(*spline, "start_s")) c.motion_start_s = r.nonNegative(*v, child(ps, "start_s"), "s");
    c.motion_duration_s =
        r.inRange(r.require(*spline, ps, "duration_s", "s"), child(ps, "duration_s"), limits::kControlDuration);
  }
  const std::string pg = child(p, "gains");
  const json& g = r.require(j, p, "gains", "{\"kp\": {joint: N m/rad, ...}, \"damping_ratio\": 0.7}");
  r.object(g, pg, {"kp", "kd", "damping_ratio"});
  const std::string pk = child(pg, "kp");
  const json& kp = r.require(g, pg, "kp", "a P gain for every moving joint, N m/rad (N/m)");
  if (!kp.is_object()) r.fail(pk, "expected an object of joint name -> P gain (N m/rad), got " + describe(kp));
  for (const auto& item : kp.items()) c.kp[item.key()] = r.inRange(item.value(), child(pk, item.key()), limits::kControlGain);
  if (const json* v = Reader::find(g, "damping_ratio")) c.damping_ratio = r.positive(*v, child(pg, "damping_ratio"), "");
  if (const json* v = Reader::find(g, "kd")) {
    const std::string pd = child(pg, "kd");
    if (!v->is_object()) r.fail(pd, "expected an object of joint name -> D gain (N m s/rad), got " + describe(*v));
    for (const auto& item : v->items()) {
      c.kd[item.key()] = r.nonNegative(item.value(), child(pd, item.key()), "N m s/rad (N s/m)");
      if (c.kd[item.key()] > limits::kControlGain.hi) r.fail(child(pd, item.key()), outOfRange(c.kd[item.key()], limits::kControlGain));
    }
  }
  if (const json* v = Reader::find(j, "compensating_rate"))
    c.rns_rate = r.choice(*v, child(p, "compensating_rate"), {"rns", "zero"}) == 0;
  if (const json* v = Reader::find(j, "compensating_feedback"))
    c.rns_feedback = r.choice(*v, child(p, "compensating_feedback"), {"rns", "pd"}) == 0;
  if (const json* v = Reader::find(j, "return_s")) {
    c.return_s = r.nonNegative(*v, child(p, "return_s"), "s (0: the reacting part at once)");
    if (c.return_s > limits::kControlDuration.hi) r.fail(child(p, "return_s"), outOfRange(c.return_s, limits::kControlDuration));
  }
  if (const json* v = Reader::find(j, "duration_s"))
    c.duration_s = r.inRange(*v, child(p, "duration_s"), limits::kControlDuration);
  if (c.motion_csv_path.empty() && !(c.duration_s > c.motion_start_s + c.motion_duration_s))
    r.fail(child(p, "duration_s"), controlTooShort(c.duration_s, c.motion_start_s + c.motion_duration_s));
  if (const json* v = Reader::find(j, "step_s")) c.step_s = r.inRange(*v, child(p, "step_s"), limits::kControlStep);
  if (c.duration_s / c.step_s > limits::kMaxControlSteps)
    r.fail(child(p, "step_s"), shortNumber(c.duration_s) + " s at a step of " + shortNumber(c.step_s) + " s is " +
                                   shortNumber(c.duration_s / c.step_s) + " RK4 steps; at most " +
                                   shortNumber(limits::kMaxControlSteps) + " (a larger step or a shorter duration)");
  if (const json* v = Reader::find(j, "phases_s")) {
    const std::string pp = child(p, "phases_s");
    if (!v->is_array() || v->empty()) r.fail(pp, "expected a non-empty array of phase end times (s), got " + describe(*v));
    for (std::size_t i = 0; i < v->size(); ++i) {
      const double t = r.positive((*v)[i], child(pp, i), "s");
      if ((!c.phases_s.empty() && t <= c.phases_s.back()) || t > c.duration_s)
        r.fail(child(pp, i), "phase ends must increase and lie within duration_s (" + shortNumber(c.duration_s) + " s)");
      c.phases_s.push_back(t);
    }
  }
  if (const json* v = Reader::find(j, "model_error")) {
    const std::string pe = child(p, "model_error");
    r.object(*v, pe, {"mass_fraction"});
    if (const json* f = Reader::find(*v, "mass_fraction")) {
      c.model_error_mass_fraction = r.nonNegative(*f, child(pe, "mass_fraction"), "fraction of each link's mass");
      if (c.model_error_mass_fraction >= 0.9)
        r.fail(child(pe, "mass_fraction"), "must be below 0.9 (a link of -90 % mass is no model error)");
    }
  }
  if (const json* v = Reader::find(j, "condition_warning")) {
    c.condition_warning = r.finite(*v, child(p, "condition_warning"), "");
    if (c.condition_warning < 1.0) r.fail(child(p, "condition_warning"), "a condition number is at least 1");
  }
  return c;
}

Mission::Expect parseExpect(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p, {"solved", "attitude_error_rad_max", "clearance_m_min", "duration_s_max",
                  "wheel_speed_fraction_max", "wheel_torque_fraction_max", "planning_time_s_max",
                  "task_position_error_m_max", "task_orientation_error_rad_max", "reaction_ratio_max",
                  "reaction_ratio_model_error_max"});
  Mission::Expect e;
  if (const json* v = Reader::find(j, "solved")) e.solved = r.boolean(*v, child(p, "solved"));
  struct Bound {
    const char* key;
    std::optional<double>* target;
    const char* unit;
  };
  const Bound bounds[] = {
      {"attitude_error_rad_max", &e.attitude_error_rad_max, "rad"},
      {"clearance_m_min", &e.clearance_m_min, "m"},
      {"duration_s_max", &e.duration_s_max, "s"},
      {"wheel_speed_fraction_max", &e.wheel_speed_fraction_max, "peak |speed| / limit"},
      {"wheel_torque_fraction_max", &e.wheel_torque_fraction_max, "peak |torque| / limit"},
      {"planning_time_s_max", &e.planning_time_s_max, "s"},
      {"task_position_error_m_max", &e.task_position_error_m_max, "m"},
      {"task_orientation_error_rad_max", &e.task_orientation_error_rad_max, "rad"},
      {"reaction_ratio_max", &e.reaction_ratio_max, "peak reaction with / without compensation"},
      {"reaction_ratio_model_error_max", &e.reaction_ratio_model_error_max,
       "peak reaction with compensation and model error / without"}};
  for (const Bound& b : bounds)
    if (const json* v = Reader::find(j, b.key)) *b.target = r.nonNegative(*v, child(p, b.key), b.unit);
  return e;
}

// Builds the document as nlohmann's own DOM parser does and follows the JSON pointer of the value
// being parsed: to report a repeated key (nlohmann would silently keep the last value) and to
// place a number that overflows a double (nlohmann throws out_of_range without a position). A
// SAX handler, not nlohmann's parser callback: the callback parser scans the whole enclosing
// array after every object it ends, which makes 100 000 obstacles cost 5e9 steps.
class PointerTracker {
 public:
  using Dom = nlohmann::detail::json_sax_dom_parser<json>;

  PointerTracker(std::string file, json& doc) : file_(std::move(file)), dom_(doc) {}

  bool null() { return element(), dom_.null(); }
  bool boolean(bool v) { return element(), dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return element(), dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return element(), dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& text) { return element(), dom_.number_float(v, text); }
  bool string(json::string_t& v) { return element(), dom_.string(v); }
  bool binary(json::binary_t& v) { return element(), dom_.binary(v); }
  bool start_object(std::size_t n) { return enter(false), dom_.start_object(n); }
  bool end_object() { return levels_.pop_back(), dom_.end_object(); }
  bool start_array(std::size_t n) { return enter(true), dom_.start_array(n); }
  bool end_array() { return levels_.pop_back(), dom_.end_array(); }
  bool key(json::string_t& key) {
    Level& top = levels_.back();
    top.token = escapeToken(key);
    if (!top.keys.insert(key).second)
      throw InputError(file_, pointer(), "duplicate key " + quote(key) + " (each key may appear once)");
    return dom_.key(key);
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    return dom_.parse_error(position, token, e);  // throws e
  }

  // The value being read: outer levels name their open child; the innermost names the key just
  // read or, in an array, the index of the element not yet complete.
  std::string pointer() const {
    std::string p;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& l = levels_[i];
      p += "/" + (i + 1 == levels_.size() && l.array ? std::to_string(l.next) : l.token);
    }
    return p;
  }

 private:
  struct Level {
    bool array = false;
    std::size_t next = 0;  // arrays: index of the next element
    std::string token;     // the current child: key or index
    std::unordered_set<std::string> keys;
  };

  void element() {
    if (!levels_.empty() && levels_.back().array) levels_.back().token = std::to_string(levels_.back().next++);
  }
  void enter(bool array) {
    element();
    levels_.push_back(Level{array, 0, {}, {}});
  }

  std::string file_;
  Dom dom_;
  std::vector<Level> levels_;
};

// nlohmann's reason without its "[json.exception.*] " and "parse error at line L, column C: "
// prefixes, on one line.
std::string parseReason(const json::exception& e) {
  std::string what = e.what();
  const std::size_t tag = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && tag != std::string::npos) what = what.substr(tag + 2);
  const std::size_t column = what.rfind("parse error", 0) == 0 ? what.find("column ") : std::string::npos;
  const std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
  if (colon != std::string::npos) what = what.substr(colon + 2);
  std::string out;
  for (char c : what) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else out += c;
  }
  return out;
}

// The unit of joint j's position, for messages.
std::string jointUnit(const RobotModel& model, int j) {
  return model.jointBody(j).joint_type == JointType::Prismatic ? "m" : "rad";
}

}  // namespace

void checkJsonText(const std::string& text, const std::string& path) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0')
      throw InputError(path, lineColumn(text, i + 1), "contains a NUL byte, which no JSON text holds (is it a binary file?)");
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(path, lineColumn(text, i + 1),
                         "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (a mission needs 5)");
    } else if (c == ']' || c == '}') {
      --depth;  // unbalanced brackets are the parser's to report
    }
  }
}

Mission parseMissionJson(const json& doc, const std::string& source_path) {
  const Reader r(source_path);
  if (!doc.is_object()) r.fail("", "expected a JSON object (a mission), got " + describe(doc));

  // The version first, so that a newer format is reported as such rather than as unknown keys.
  const json& version = r.require(doc, "", "rnsplan", "the mission format version: 1");
  if (!version.is_number() || version.get<double>() != kMissionFormatVersion)
    r.fail("/rnsplan", "unsupported mission format version " +
                           (version.is_primitive() ? shorten(version.dump(), 40) : describe(version)) +
                           " (this rnsplan reads format 1)");

  r.object(doc, "", {"$schema", "rnsplan", "name", "description", "robot", "base", "gravity_m_s2", "start",
                     "environment", "tasks", "reaction", "limits", "planner", "output", "control", "expect",
                     "identify"});
  Mission m;
  m.source = source_path;
  if (const json* v = Reader::find(doc, "$schema")) r.string(*v, "/$schema", "URI of the mission schema");

  m.name = r.string(r.require(doc, "", "name", "the mission's name, which names its output folder"),
                    "/name", "mission name");
  const bool name_ok = std::isalnum(static_cast<unsigned char>(m.name[0])) &&
                       std::all_of(m.name.begin(), m.name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
                       });
  if (!name_ok)
    r.fail("/name", quote(m.name) + " cannot name the output folder; use letters, digits, '.', '_' "
                                     "and '-', starting with a letter or digit");
  if (const json* v = Reader::find(doc, "description")) {
    if (!v->is_string()) r.fail("/description", "expected a string, got " + describe(*v));
    m.description = v->get<std::string>();
  }

  m.robot = parseRobot(r, r.require(doc, "", "robot", "an object with at least \"urdf\""), "/robot");
  if (const json* v = Reader::find(doc, "start")) m.start = parseStart(r, *v, "/start");

  if (const json* v = Reader::find(doc, "environment")) {
    if (!v->is_array()) r.fail("/environment", "expected an array of obstacles, got " + describe(*v));
    FirstUse first;
    for (std::size_t i = 0; i < v->size(); ++i) {
      m.environment.push_back(parseObstacle(r, (*v)[i], child("/environment", i)));
      if (const auto k = first.earlier(m.environment[i].name, i))
        r.fail(child(child("/environment", i), "name"),
               "obstacle name " + quote(m.environment[i].name) + " is already used by /environment/" +
                   std::to_string(*k) + "; names must be unique");
    }
  }

  if (const json* v = Reader::find(doc, "base")) m.flexible_base = parseBase(r, *v, "/base");
  if (const json* v = Reader::find(doc, "gravity_m_s2"))
    m.gravity = r.vector3(*v, "/gravity_m_s2", "gravity in the inertial frame", limits::kGravity);
  if (const json* v = Reader::find(doc, "control")) m.control = parseControl(r, *v, "/control");
  if (m.control && !m.flexible_base)
    r.fail("/control", "needs a flexible base: give /base/flexible (coordinates, stiffness, damping)");

  static const json no_tasks = json::array();
  const json& tasks = m.control && !Reader::find(doc, "tasks")
                          ? no_tasks
                          : r.require(doc, "", "tasks", "a non-empty array of tasks");
  if (!tasks.is_array() || (tasks.empty() && &tasks != &no_tasks))
    r.fail("/tasks", "expected a non-empty array of tasks, got " + describe(tasks) +
                         (tasks.is_array() ? " with none" : ""));
  FirstUse first_task;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    m.tasks.push_back(parseTask(r, tasks[i], child("/tasks", i)));
    if (const auto k = first_task.earlier(m.tasks[i].name, i))
      r.fail(child(child("/tasks", i), "name"), "task name " + quote(m.tasks[i].name) + " is already used by /tasks/" +
                                                    std::to_string(*k) + "; names must be unique");
  }

  if (const json* v = Reader::find(doc, "reaction")) m.reaction = parseReaction(r, *v, "/reaction");
  if (m.reaction.wheels != WheelMode::Off && m.robot.reaction_wheels.empty())
    r.fail("/reaction/wheels", std::string("\"") + toString(m.reaction.wheels) +
                                   "\" needs reaction wheels, and /robot/reaction_wheels lists none "
                                   "(list them, or use \"off\")");
  if (const json* v = Reader::find(doc, "limits")) m.limits = parseLimits(r, *v, "/limits");
  if (const json* v = Reader::find(doc, "planner")) m.planner = parsePlanner(r, *v, "/planner");
  if (const json* v = Reader::find(doc, "output")) {
    r.object(*v, "/output", {"dt"});
    if (const json* dt = Reader::find(*v, "dt")) m.output.dt = r.inRange(*dt, "/output/dt", limits::kOutputDt);
  }
  if (const json* v = Reader::find(doc, "expect")) m.expect = parseExpect(r, *v, "/expect");
  if (const json* v = Reader::find(doc, "identify")) {
    r.object(*v, "/identify", {"unknown_links"});
    if (const json* links = Reader::find(*v, "unknown_links"))
      m.identify.unknown_links = r.names(*links, "/identify/unknown_links", "link name", true);
  }
  return m;
}

json parseJsonText(const std::string& text, const std::string& path) {
  checkJsonText(text, path);
  json doc;
  PointerTracker tracker(path, doc);
  try {
    json::sax_parse(text, &tracker);
  } catch (const json::parse_error& e) {
    throw InputError(path, lineColumn(text, e.byte), "invalid JSON: " + parseReason(e));
  } catch (const json::out_of_range& e) {  // a number beyond the range of a double
    throw InputError(path, tracker.pointer(),
                     "expected a finite number, got one too large for a double (" + parseReason(e) + ")");
  }
  return doc;
}

Mission parseMissionFile(const std::string& path) {
  return parseMissionJson(parseJsonText(readInputFile(path, "mission file"), path), path);
}

RobotModel loadMissionRobot(const Mission& mission, bool strict_inertia) {
  UrdfLoadOptions options;
  options.strict = strict_inertia;
  options.locked_joints = mission.robot.locked_joints;
  options.locked_joints_file = mission.source;
  options.locked_joints_place = "/robot/locked_joints";
  RobotModel model = loadUrdfFile(mission.robot.urdf_path, options);
  if (model.numJoints() == 0 && !mission.robot.locked_joints.empty())
    throw InputError(mission.source, "/robot/locked_joints",
                     "locks every moving joint of robot " + quote(model.name()) + ": leave the joints the tasks move free");
  return model;
}

void validateMissionAgainstRobot(const Mission& m, const RobotModel& model) {
  const Reader r(m.source);
  const std::string robot = "robot " + quote(model.name());
  const std::vector<std::string>& joints = model.jointNames();
  const std::vector<std::string> links = model.frameNames();
  const auto isWheel = [&](const std::string& name) {
    return std::find(m.robot.reaction_wheels.begin(), m.robot.reaction_wheels.end(), name) !=
           m.robot.reaction_wheels.end();
  };
  // A joint of robot.locked_joints is not in the model: named elsewhere, it is refused as locked.
  const auto failIfLocked = [&](const std::string& name, const std::string& pointer) {
    if (m.robot.locked_joints.count(name))
      r.fail(pointer, "joint " + quote(name) + " is locked (/robot/locked_joints): it does not move; unlock it "
                      "or leave it out here");
  };
  const auto joint = [&](const std::string& name, const std::string& pointer) {
    const std::optional<int> j = model.findJoint(name);
    if (!j) {
      failIfLocked(name, pointer);
      r.fail(pointer, "no joint " + quote(name) + " in " + robot + " (" + suggestion(name, joints) +
                          "joints: " + joinNames(joints) + ")");
    }
    return *j;
  };
  const auto link = [&](const std::string& name, const std::string& pointer) {
    const std::optional<int> f = model.findFrame(name);
    if (!f)
      r.fail(pointer, "no link " + quote(name) + " in " + robot + " (" + suggestion(name, links) +
                          "links: " + joinNames(links) + ")");
    return *f;
  };
  const auto withinLimits = [&](const JointValues& values, const std::string& pointer) {
    for (const auto& [name, value] : values) {
      const std::string p = child(pointer, name);
      const int j = joint(name, p);
      const Body& b = model.jointBody(j);
      if (value < b.lower || value > b.upper)
        r.fail(p, number(value) + " " + jointUnit(model, j) + " is outside the limits [" + number(b.lower) +
                      ", " + number(b.upper) + "] " + jointUnit(model, j) + " of joint " + quote(name));
    }
  };

  for (std::size_t i = 0; i < m.robot.reaction_wheels.size(); ++i)
    failIfLocked(m.robot.reaction_wheels[i], child("/robot/reaction_wheels", i));
  validateWheels(model, m.robot.reaction_wheels, m.source, "/robot/reaction_wheels");
  for (std::size_t i = 0; i < m.robot.disabled_collisions.size(); ++i) {
    const std::string p = child("/robot/disabled_collisions", i);
    link(m.robot.disabled_collisions[i].first, child(p, 0));
    link(m.robot.disabled_collisions[i].second, child(p, 1));
  }
  withinLimits(m.start.joints, "/start/joints");
  // The loader bounds each URDF speed; the scale must not take one below the bound either.
  for (int j = 0; j < model.numJoints(); ++j) {
    const double urdf_speed = model.jointBody(j).velocity_limit;
    const double speed = m.limits.joint_velocity_scale * urdf_speed;
    if (urdf_speed > 0.0 && !isWheel(model.jointName(j)) && !limits::kJointSpeed.contains(speed))
      r.fail("/limits/joint_velocity_scale",
             shortNumber(m.limits.joint_velocity_scale) + " scales the velocity limit " + shortNumber(urdf_speed) +
                 " of joint " + quote(model.jointName(j)) + " to " + shortNumber(speed) +
                 "; a scaled limit must be " + rangeText(limits::kJointSpeed) + " (" + limits::kJointSpeed.why + ")");
  }
  for (std::size_t i = 0; i < m.tasks.size(); ++i) {
    const std::string pg = child(child("/tasks", i), "goal");
    if (const auto* g = std::get_if<Mission::JointGoal>(&m.tasks[i].goal)) {
      withinLimits(g->joints, child(pg, "joints"));
      for (const auto& entry : g->joints)
        if (isWheel(entry.first))
          r.fail(child(child(pg, "joints"), entry.first),
                 quote(entry.first) + " is a reaction wheel; a goal names arm joints only");
    } else {
      const std::string& name = std::get<Mission::LinkGoal>(m.tasks[i].goal).link;
      const std::string p = child(pg, "link");
      // The goal link must move with an arm joint: not with the base alone, not with a wheel.
      const int body = model.frames()[link(name, p)].body;
      if (body == 0)
        r.fail(p, quote(name) + " is the base link or fixed to it: it moves only with the base, whose attitude "
                  "the planner holds; name a link of an arm");
      for (int b = body; b != 0; b = model.body(b).parent)
        if (isWheel(model.jointName(b - 1)))
          r.fail(p, quote(name) + " turns with reaction wheel " + quote(model.jointName(b - 1)) +
                        "; name a link of an arm");
    }
  }
  for (std::size_t i = 0; i < m.identify.unknown_links.size(); ++i)
    link(m.identify.unknown_links[i], child("/identify/unknown_links", i));
  if (m.reaction.compensators) {
    for (std::size_t i = 0; i < m.reaction.compensators->size(); ++i) {
      const std::string& name = (*m.reaction.compensators)[i];
      const std::string p = child("/reaction/compensators", i);
      joint(name, p);
      if (isWheel(name))
        r.fail(p, quote(name) + " is a reaction wheel (/robot/reaction_wheels); compensators are arm joints");
    }
  }
  if (m.flexible_base && m.gravity.norm() > 0.0)
    for (std::size_t i = 0; i < m.flexible_base->coordinates.size(); ++i)
      if (m.flexible_base->stiffness[i] == 0.0)
        r.fail(child("/base/flexible/stiffness", i), "coordinate " + quote(m.flexible_base->coordinates[i]) +
                                                          " has no stiffness under gravity (/gravity_m_s2): the "
                                                          "base would fall; give it a spring or set gravity to 0");
  if (m.control) {
    const Mission::Control& c = *m.control;
    for (std::size_t i = 0; i < c.compensators.size(); ++i) {
      const std::string p = child("/control/compensators", i);
      joint(c.compensators[i], p);
      if (c.motion.count(c.compensators[i]))
        r.fail(p, quote(c.compensators[i]) + " is in /control/motion/spline/joints: a joint is driven or compensating, not both");
    }
    const auto start = [&](const std::string& name) {
      const auto it = m.start.joints.find(name);
      return it == m.start.joints.end() ? 0.0 : it->second;
    };
    for (const auto& [name, delta] : c.motion) {
      const std::string p = child("/control/motion/spline/joints", name);
      const Body& b = model.jointBody(joint(name, p));
      const double end = start(name) + delta;
      if (end < b.lower || end > b.upper)
        r.fail(p, "the motion ends at " + number(end) + " " + jointUnit(model, *model.findJoint(name)) +
                      ", outside the limits [" + number(b.lower) + ", " + number(b.upper) + "] of joint " + quote(name));
    }
    for (const auto& entry : c.kp) joint(entry.first, child("/control/gains/kp", entry.first));
    for (const auto& entry : c.kd) joint(entry.first, child("/control/gains/kd", entry.first));
    for (const std::string& name : joints)
      if (!c.kp.count(name))
        r.fail("/control/gains/kp", "no P gain for joint " + quote(name) + "; every moving joint needs one (N m/rad)");
  }
}

std::string controlTooShort(double duration_s, double motion_end_s) {
  return shortNumber(duration_s) + " s ends before the motion does (at " + shortNumber(motion_end_s) +
         " s); simulate past it to see the settling";
}

std::vector<std::string> wrapContinuousJointGoals(Mission& m, const RobotModel& model) {
  std::vector<std::string> notes;
  for (Mission::Task& task : m.tasks) {
    auto* goal = std::get_if<Mission::JointGoal>(&task.goal);
    if (!goal) continue;
    for (auto& [name, value] : goal->joints) {
      const int j = *model.findJoint(name);
      if (model.jointBody(j).joint_type != JointType::Continuous) continue;
      const auto start = m.start.joints.find(name);
      const double from = start == m.start.joints.end() ? 0.0 : start->second;
      const double turns = std::round((value - from) / (2.0 * M_PI));
      if (turns == 0.0) continue;
      const double wrapped = value - turns * 2.0 * M_PI;
      notes.push_back("task " + quote(task.name) + ": continuous joint " + quote(name) + " goal " + number(value) +
                      " rad is planned as " + number(wrapped) + " rad, the same angle " +
                      number(std::abs(turns)) + " turn(s) nearer its start value " + number(from) +
                      " rad (angles are in radians; was it written in degrees?)");
      value = wrapped;
    }
  }
  return notes;
}

std::vector<std::string> degreeLikeAngles(const Mission& m, const RobotModel& model) {
  std::vector<std::string> warnings;
  const auto rpy = [&](const Eigen::Vector3d& a, const std::string& pointer) {
    if (a.cwiseAbs().maxCoeff() > M_PI)
      warnings.push_back(m.source + ": " + pointer + ": [" + number(a(0)) + ", " + number(a(1)) + ", " +
                         number(a(2)) + "] has an angle beyond pi; rpy is in radians (degrees? 90 deg = 1.5708 rad)");
  };
  rpy(m.start.base_pose.rpy, "/start/base_pose/rpy");
  for (std::size_t i = 0; i < m.environment.size(); ++i)
    rpy(m.environment[i].pose.rpy, child(child(child("/environment", i), "pose"), "rpy"));
  for (std::size_t i = 0; i < m.tasks.size(); ++i) {
    const std::string pg = child(child("/tasks", i), "goal");
    if (const auto* g = std::get_if<Mission::LinkGoal>(&m.tasks[i].goal)) {
      if (g->rpy) rpy(*g->rpy, child(pg, "rpy"));
      continue;
    }
    for (const auto& [name, value] : std::get<Mission::JointGoal>(m.tasks[i].goal).joints)
      if (model.jointBody(*model.findJoint(name)).joint_type == JointType::Revolute && std::abs(value) > 2.0 * M_PI)
        warnings.push_back(m.source + ": " + child(child(pg, "joints"), name) + ": " + number(value) +
                           " rad is more than a full turn; joint values are in radians (degrees?)");
  }
  return warnings;
}

}  // namespace rnsplan
