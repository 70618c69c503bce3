// Trajectory CSV and task-span readers (see csv_reader.hpp).
#include "trajectory/csv_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mission/mission.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "model/limits.hpp"
#include "model/robot_model.hpp"

namespace rnsplan {
namespace {

// A unit quaternion written with %.12g is off by ~1e-12; a norm further than this from 1 is a
// wrong column, not rounding.
constexpr double kQuaternionNormTolerance = 1e-6;
// A component of a unit quaternion (with the slack above); the norm is checked per row.
constexpr NumberRange kQuaternionComponent{-1.1, 1.1, "", "a component of a unit quaternion"};

const char* const kBaseColumns[] = {"base.x", "base.y", "base.z", "base.qw", "base.qx", "base.qy", "base.qz"};
const char* const kTwistColumns[] = {"base.vx", "base.vy", "base.vz", "base.wx", "base.wy", "base.wz"};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string place(std::size_t line, const std::string& column = "") {
  return "line " + std::to_string(line) + (column.empty() ? "" : ", column " + column);
}

double parseCell(const std::string& cell, const std::string& source, std::size_t line, const std::string& column) {
  if (cell.empty()) throw InputError(source, place(line, column), "empty cell (expected a number)");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE)
    throw InputError(source, place(line, column), "\"" + cell + "\" is not a number");
  if (!std::isfinite(v)) throw InputError(source, place(line, column), "\"" + cell + "\" is not a finite number");
  return v;
}

// What a column holds: the time, q or dq of joint `index`, or base component `index`.
struct Column {
  enum class Kind { Time, Position, Rate, Acceleration, Base, Twist } kind = Kind::Time;
  int index = 0;
};

std::vector<std::string> expectedColumns(const std::vector<std::string>& joints) {
  std::vector<std::string> cols{"t"};
  for (const std::string& j : joints) cols.push_back("q." + j);
  for (const std::string& j : joints) cols.push_back("dq." + j);
  return cols;
}

std::string expectedText(const std::vector<std::string>& joints) {
  return "expected columns: " + joinNames(expectedColumns(joints), 1000) + ", optionally ddq.<joint> of every joint, " +
         joinNames(std::vector<std::string>(std::begin(kBaseColumns), std::end(kBaseColumns))) + " and " +
         joinNames(std::vector<std::string>(std::begin(kTwistColumns), std::end(kTwistColumns)));
}

std::vector<Column> parseHeader(const std::string& header, const std::string& source,
                                const std::vector<std::string>& joints) {
  std::map<std::string, Column> known{{"t", {Column::Kind::Time, 0}}};
  for (std::size_t j = 0; j < joints.size(); ++j) {
    known["q." + joints[j]] = {Column::Kind::Position, static_cast<int>(j)};
    known["dq." + joints[j]] = {Column::Kind::Rate, static_cast<int>(j)};
    known["ddq." + joints[j]] = {Column::Kind::Acceleration, static_cast<int>(j)};
  }
  for (int b = 0; b < 7; ++b) known[kBaseColumns[b]] = {Column::Kind::Base, b};
  for (int b = 0; b < 6; ++b) known[kTwistColumns[b]] = {Column::Kind::Twist, b};

  std::vector<Column> columns;
  std::map<std::string, bool> seen;
  for (const std::string& name : splitCells(header)) {
    const auto it = known.find(name);
    if (it == known.end())
      throw InputError(source, place(1), "unknown column \"" + name + "\" (" + expectedText(joints) + ")");
    if (seen[name]) throw InputError(source, place(1), "column \"" + name + "\" appears twice");
    seen[name] = true;
    columns.push_back(it->second);
  }
  std::vector<std::string> missing;
  for (const std::string& name : expectedColumns(joints))
    if (!seen[name]) missing.push_back(name);
  if (!missing.empty())
    throw InputError(source, place(1), "missing column" + std::string(missing.size() > 1 ? "s " : " ") +
                                           joinNames(missing) + " (" + expectedText(joints) + ")");
  // A group of columns that comes whole or not at all.
  const auto allOrNone = [&](const auto& group, const std::string& what) {
    std::vector<std::string> absent;
    for (const auto& b : group)
      if (!seen[std::string(b)]) absent.emplace_back(b);
    if (!absent.empty() && absent.size() < std::size(group))
      throw InputError(source, place(1), what + " or none; missing " + joinNames(absent));
  };
  std::vector<std::string> accelerations;
  for (const std::string& j : joints) accelerations.push_back("ddq." + j);
  allOrNone(accelerations, "the accelerations need a ddq.<joint> column for every joint");
  allOrNone(kBaseColumns, "the base pose needs all seven base.* columns");
  allOrNone(kTwistColumns, "the base twist needs all six columns base.vx .. base.wz");
  return columns;
}

}  // namespace

TrajectoryFile parseTrajectoryCsv(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& joint_names) {
  // A UTF-8 byte-order mark before the header is dropped, as the mission parser (nlohmann) does.
  const std::string kBom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, kBom.size(), kBom) == 0 ? text.substr(kBom.size()) : text);
  std::string line;
  std::size_t line_no = 1;
  if (!std::getline(in, line) || trim(line).empty())
    throw InputError(source, place(1), "expected the header row (" + expectedText(joint_names) + ")");
  const std::vector<Column> columns = parseHeader(line, source, joint_names);
  const std::vector<std::string> names = splitCells(line);

  TrajectoryFile file;
  Trajectory& tr = file.trajectory;
  tr.joint_names = joint_names;
  const Eigen::Index n = static_cast<Eigen::Index>(joint_names.size());
  const auto has = [&](Column::Kind kind) {
    return std::any_of(columns.begin(), columns.end(), [&](const Column& c) { return c.kind == kind; });
  };
  file.has_base_pose = has(Column::Kind::Base);
  file.has_base_twist = has(Column::Kind::Twist);
  const bool accelerations = has(Column::Kind::Acceleration);
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != columns.size())
      throw InputError(source, place(line_no), "has " + std::to_string(cells.size()) + " cells, the header has " +
                                                   std::to_string(columns.size()));
    TrajectorySample s;
    s.q.resize(n);
    s.dq.resize(n);
    if (accelerations) s.ddq.resize(n);
    double base[7] = {0, 0, 0, 1, 0, 0, 0};
    double twist[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const double v = parseCell(cells[c], source, line_no, names[c]);
      // Huge values would reach FCL (whose GJK aborts the process on them) and the dynamics.
      const NumberRange& range = columns[c].kind == Column::Kind::Time       ? limits::kSampleTime
                                 : columns[c].kind == Column::Kind::Position ? limits::kJointPosition
                                 : columns[c].kind == Column::Kind::Rate     ? limits::kJointRate
                                 : columns[c].kind == Column::Kind::Acceleration ? limits::kJointSampleAcceleration
                                 : columns[c].kind == Column::Kind::Twist    ? limits::kBaseTwist
                                 : columns[c].index < 3                      ? limits::kCoordinate
                                                                             : kQuaternionComponent;
      if (!range.contains(v)) throw InputError(source, place(line_no, names[c]), outOfRange(v, range));
      switch (columns[c].kind) {
        case Column::Kind::Time: s.t = v; break;
        case Column::Kind::Position: s.q(columns[c].index) = v; break;
        case Column::Kind::Rate: s.dq(columns[c].index) = v; break;
        case Column::Kind::Acceleration: s.ddq(columns[c].index) = v; break;
        case Column::Kind::Base: base[columns[c].index] = v; break;
        case Column::Kind::Twist: twist[columns[c].index] = v; break;
      }
    }
    if (!tr.samples.empty() && !(s.t > tr.samples.back().t)) {
      std::ostringstream os;
      os.precision(12);
      os << "t = " << s.t << " does not increase (the previous row has t = " << tr.samples.back().t << ")";
      throw InputError(source, place(line_no, "t"), os.str());
    }
    if (!tr.samples.empty() && s.t - tr.samples.back().t < limits::kMinSampleSpacing)
      throw InputError(source, place(line_no, "t"),
                       "t = " + shortNumber(s.t) + " s is only " + shortNumber(s.t - tr.samples.back().t) +
                           " s after the previous row; samples must be at least " +
                           shortNumber(limits::kMinSampleSpacing) + " s apart (the finest integrator step)");
    s.p_IB = Eigen::Vector3d(base[0], base[1], base[2]);
    const Eigen::Quaterniond quat(base[3], base[4], base[5], base[6]);
    if (std::abs(quat.norm() - 1.0) > kQuaternionNormTolerance) {
      std::ostringstream os;
      os.precision(12);
      os << "the base quaternion (base.qw, base.qx, base.qy, base.qz) has norm " << quat.norm()
         << "; it must be a unit quaternion";
      throw InputError(source, place(line_no), os.str());
    }
    s.q_IB = quat.normalized();
    s.v_B = Eigen::Vector3d(twist[0], twist[1], twist[2]);
    s.w_B = Eigen::Vector3d(twist[3], twist[4], twist[5]);
    tr.samples.push_back(std::move(s));
  }
  if (tr.samples.size() < 2)
    throw InputError(source, "", "has " + std::to_string(tr.samples.size()) +
                                     " sample row(s) after the header; a trajectory needs at least 2");
  tr.dt = (tr.samples.back().t - tr.samples.front().t) / static_cast<double>(tr.samples.size() - 1);
  return file;
}

TrajectoryFile readTrajectoryCsv(const std::string& path, const std::vector<std::string>& joint_names) {
  return parseTrajectoryCsv(readInputFile(path, "trajectory file"), path, joint_names);
}

std::vector<TaskSpan> readTaskSpans(const std::string& path) {
  const std::string text = readInputFile(path, "task-span file (trajectory.json)");
  const nlohmann::json doc = parseJsonText(text, path);
  if (!doc.is_object() || !doc.contains("tasks") || !doc["tasks"].is_array())
    throw InputError(path, "/tasks", "expected a list of {\"name\", \"start\", \"end\"}");
  std::vector<TaskSpan> spans;
  const nlohmann::json& tasks = doc["tasks"];
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string at = "/tasks/" + std::to_string(i);
    const nlohmann::json& t = tasks[i];
    if (!t.is_object() || !t.contains("name") || !t["name"].is_string())
      throw InputError(path, at + "/name", "expected the task's name (a string)");
    TaskSpan span;
    span.name = t["name"].get<std::string>();
    for (const char* key : {"start", "end"}) {
      if (!t.contains(key) || !t[key].is_number())
        throw InputError(path, at + "/" + key, "expected a time in seconds (a number)");
    }
    span.start = t["start"].get<double>();
    span.end = t["end"].get<double>();
    if (!(span.end >= span.start))
      throw InputError(path, at + "/end", "the task ends before it starts");
    if (!spans.empty() && span.start < spans.back().end)
      throw InputError(path, at + "/start", "the task starts before the previous one ends");
    spans.push_back(std::move(span));
  }
  return spans;
}

}  // namespace rnsplan
