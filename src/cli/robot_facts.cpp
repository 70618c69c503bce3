// Model facts: everything `inspect` reports, computed once through the dynamics layer.
#include "cli/robot_facts.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <variant>
#include <vector>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"
#include "dynamics/rns_brackets.hpp"
#include "model/errors.hpp"

namespace rnsplan::cli {
namespace {

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

nlohmann::json vec(const Eigen::VectorXd& v) {
  return nlohmann::json(std::vector<double>(v.data(), v.data() + v.size()));
}

double conditionNumber(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const Eigen::VectorXd s = svd.singularValues();
  return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : INFINITY;
}

std::string vectorText(const Eigen::Vector3d& v) {
  std::ostringstream os;
  const Eigen::Vector3d u = v.array() + 0.0;  // -0 prints as 0
  os << std::setprecision(4) << std::fixed << "[" << u(0) << ", " << u(1) << ", " << u(2) << "]";
  return os.str();
}

Eigen::Vector3d vector3(const nlohmann::json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

std::optional<std::string> couplingRankWarning(const Eigen::VectorXd& sv, const std::string& whose,
                                               const std::string& where) {
  if (sv.size() != 3 || !(sv(2) < kNearSingularRatio * sv(0))) return std::nullopt;
  if (sv(2) <= kCouplingRankTolerance * sv(0))
    return whose + " coupling has rank < 3 " + where +
           " (a planar arm, or a singular pose): their reaction leaves some base rotation axes untouched";
  std::ostringstream ratio;
  ratio << std::setprecision(3) << sv(2) / sv(0);
  return whose + " coupling is nearly rank-deficient " + where + " (sigma_min / sigma_max = " + ratio.str() +
         "): the RNS turns abruptly near here and the planner's steps get short; move the joints away from "
         "this configuration if the search struggles";
}

Eigen::Isometry3d baseAtFixedCom(const RobotModel& model, const Eigen::VectorXd& q_ref,
                                 const Eigen::Isometry3d& X_IB_ref, const Eigen::VectorXd& q) {
  Workspace ws(model);
  forwardKinematics(model, ws, q_ref);
  compositeInertias(model, ws);
  const Eigen::Vector3d r_IG = X_IB_ref * ws.com;
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  Eigen::Isometry3d X_IB = X_IB_ref;
  X_IB.translation() = basePositionForCom(ws, X_IB_ref.linear(), r_IG);
  return X_IB;
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch), R(2,1) / R(2,2) = tan(roll),
  // R(1,0) / R(0,0) = tan(yaw); at pitch = +-pi/2 only roll -+ yaw is defined, yaw = 0 is taken.
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12) return Eigen::Vector3d(std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0);
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

nlohmann::json framePoses(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_IB) {
  Workspace ws(model);
  forwardKinematics(model, ws, q);
  nlohmann::json out = nlohmann::json::array();
  for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
    const Eigen::Isometry3d X_IF = X_IB * framePoseInBase(model, ws, f);
    out.push_back({{"link", model.frames()[f].name},
                   {"body", model.body(model.frames()[f].body).name},
                   {"xyz", vec(X_IF.translation())},
                   {"rpy", vec(rollPitchYaw(X_IF.linear()))}});
  }
  return out;
}

std::string framePosesText(const nlohmann::json& frames) {
  std::ostringstream os;
  os << "link poses   (inertial frame, base placed by the fixed CoM; xyz m, rpy rad)\n";
  for (const auto& f : frames)
    os << "  " << std::left << std::setw(22) << f["link"].get<std::string>() << " xyz "
       << vectorText(vector3(f["xyz"])) << "  rpy " << vectorText(vector3(f["rpy"])) << "\n";
  return os.str();
}

nlohmann::json goalLinkPositions(const Mission& mission, const RobotModel& model, const Eigen::VectorXd& q,
                                 const Eigen::Isometry3d& X_IB) {
  Workspace ws(model);
  forwardKinematics(model, ws, q);
  nlohmann::json out = nlohmann::json::array();
  for (const Mission::Task& task : mission.tasks) {
    const auto* goal = std::get_if<Mission::LinkGoal>(&task.goal);
    if (!goal) continue;
    const Eigen::Vector3d p = X_IB * framePoseInBase(model, ws, *model.findFrame(goal->link)).translation();
    out.push_back({{"task", task.name},
                   {"link", goal->link},
                   {"xyz", vec(p)},
                   {"goal", vec(goal->xyz)},
                   {"distance_m", (p - goal->xyz).norm()}});
  }
  return out;
}

std::string goalLinkText(const nlohmann::json& entry) {
  std::ostringstream os;
  os << entry["link"].get<std::string>() << " at " << vectorText(vector3(entry["xyz"])) << " m, " << std::setprecision(4)
     << std::fixed << entry["distance_m"].get<double>() << " m from the goal " << vectorText(vector3(entry["goal"]));
  return os.str();
}

nlohmann::json robotFacts(const RobotModel& model, const Eigen::VectorXd& q) {
  Workspace ws(model);
  const int n = model.numJoints();
  nlohmann::json j;
  j["robot"] = model.name();
  j["urdf"] = model.source();
  j["dof"] = n;
  j["bodies"] = model.numBodies();
  j["joints"] = model.jointNames();
  nlohmann::json details = nlohmann::json::array();
  std::vector<std::string> wheels;
  for (int k = 0; k < n; ++k) {
    const Body& b = model.jointBody(k);
    nlohmann::json d{{"name", b.joint_name}, {"type", toString(b.joint_type)},
                     {"parent", model.body(b.parent).name}, {"child", b.name},
                     {"velocity_limit", b.velocity_limit}, {"effort_limit", b.effort_limit}};
    if (b.joint_type != JointType::Continuous) {
      d["lower"] = b.lower;
      d["upper"] = b.upper;
    }
    details.push_back(d);
    if (model.isWheelCandidate(k)) wheels.push_back(b.joint_name);
  }
  j["joint_details"] = details;
  j["wheel_candidates"] = wheels;
  j["q"] = vec(q);

  crba(model, ws, q);
  const Eigen::MatrixXd H = ws.H;
  rnsProjector(model, ws, q);
  j["mass"] = ws.mass;
  j["com"] = vec(ws.com);
  j["coupling"] = rows(ws.Hbar);
  j["coupling_singular_values"] = vec(ws.coupling_singular_values.head(std::min(3, n)));
  j["rank"] = ws.coupling_rank;
  j["rns_dimension"] = n - ws.coupling_rank;
  j["rns_basis"] = rows(rnsBasis(model, ws, q));
  std::vector<int> all(n);
  for (int k = 0; k < n; ++k) all[k] = k;
  const BracketAnalysis brackets = analyzeBrackets(model, ws, q, all);
  j["bracket_span_rank"] = brackets.span_rank;
  j["bracket_sigma"] = brackets.sigma_b;  // +inf (nothing across the RNS) is written as null
  const Eigen::Index k = std::min(3, n);
  const double smin = k > 0 ? ws.coupling_singular_values(k - 1) : 0.0;
  j["coupling_sigma_min"] = smin;
  j["coupling_condition"] = smin > 0.0 ? ws.coupling_singular_values(0) / smin : INFINITY;
  j["inertia_condition"] = conditionNumber(H);
  j["system_inertia_about_com"] = rows(ws.Hw);
  j["system_inertia_condition"] = conditionNumber(ws.Hw);
  std::vector<std::string> warnings = model.warnings();
  if (const auto w = couplingRankWarning(ws.coupling_singular_values.head(k), "the joints'", "at this configuration"))
    warnings.push_back(*w);
  j["warnings"] = warnings;
  return j;
}

std::string robotFactsText(const nlohmann::json& f) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "robot        " << f["robot"].get<std::string>() << "  (" << f["urdf"].get<std::string>() << ")\n";
  os << "mass         " << f["mass"].get<double>() << " kg\n";
  const auto com = f["com"].get<std::vector<double>>();
  os << "CoM (base)   [" << com[0] << ", " << com[1] << ", " << com[2] << "] m\n";
  os << "DOF          " << f["dof"].get<int>() << " moving joints, " << f["bodies"].get<int>() << " bodies\n";
  os << "joints      ";
  for (const auto& d : f["joint_details"]) {
    os << " " << d["name"].get<std::string>() << "(" << d["type"].get<std::string>().substr(0, 4) << ")";
  }
  os << "\n";
  const auto wheels = f["wheel_candidates"].get<std::vector<std::string>>();
  os << "wheel candidates " << (wheels.empty() ? std::string("none (no continuous joint on the base)") : joinNames(wheels))
     << "\n";
  os << "coupling     rank " << f["rank"].get<int>() << ", singular values";
  for (double s : f["coupling_singular_values"].get<std::vector<double>>()) os << " " << s;
  os << " kg m^2\n";
  const double sigma_b = f["bracket_sigma"].is_null() ? INFINITY : f["bracket_sigma"].get<double>();
  os << "RNS          dimension " << f["rns_dimension"].get<int>() << ", "
     << bracketSpanText(f["bracket_span_rank"].get<int>(), f["dof"].get<int>(), sigma_b) << "\n";
  os << "conditioning Hbar sigma_min " << f["coupling_sigma_min"].get<double>() << ", cond(Hbar) "
     << f["coupling_condition"].get<double>() << ", cond(H) " << f["inertia_condition"].get<double>()
     << ", cond(Hw) " << f["system_inertia_condition"].get<double>() << "\n";
  for (const auto& w : f["warnings"]) os << "warning: " << w.get<std::string>() << "\n";
  return os.str();
}

std::string bracketSpanText(int span_rank, int joints, double sigma_b) {
  std::ostringstream os;
  os << std::setprecision(3) << "brackets span " << span_rank << " of " << joints;
  if (!std::isfinite(sigma_b))
    os << " (nothing across the RNS: every joint direction is reactionless)";
  else if (span_rank < joints)
    os << ", sigma_b = 0 (the first-level brackets do not span here)";
  else
    os << ", sigma_b = " << sigma_b << " rad/rad^2";
  return os.str();
}

Eigen::VectorXd parseJointAssignments(const RobotModel& model, const std::string& text,
                                      const std::string& source) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints());
  std::vector<bool> given(static_cast<std::size_t>(model.numJoints()), false);
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(source, "\"" + item + "\"", "expected joint=value, e.g. arm_j1=0.5");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    const std::optional<int> j = model.findJoint(name);
    if (!j)
      throw InputError(source, "\"" + item + "\"", "no joint \"" + name + "\" in robot \"" + model.name() +
                                                       "\" (joints: " + joinNames(model.jointNames()) + ")");
    if (given[static_cast<std::size_t>(*j)])
      throw InputError(source, "\"" + item + "\"", "joint \"" + name + "\" is given twice; give each joint once");
    given[static_cast<std::size_t>(*j)] = true;
    std::size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !std::isfinite(v))
      throw InputError(source, "\"" + item + "\"", "\"" + value + "\" is not a finite number (rad or m)");
    const Body& b = model.jointBody(*j);
    if (v < b.lower || v > b.upper) {
      std::ostringstream os;
      os << name << " = " << v << " is outside its limits [" << b.lower << ", " << b.upper << "]";
      throw InputError(source, "\"" + item + "\"", os.str());
    }
    q(*j) = v;
  }
  return q;
}

}  // namespace rnsplan::cli
