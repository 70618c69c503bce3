// What a new user meets when bringing a robot of their own, through the CLI binary, on a small
// robot written here: where the goal link is (check, inspect --frames, against forward
// kinematics computed by hand), links without collision shapes, failure reasons that name the
// limit and its knob, angles that look like degrees, goals inside shapes, every colliding pair
// at the start, the near-singularity warning in inspect, plan --dt and the size warning, the
// solved prefix of a mission whose later task fails, and robot.locked_joints.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "trajectory/export.hpp"

namespace rnsplan {
namespace {

using test::CliRun;
using test::runCli;
using test::TempDir;
using json = nlohmann::json;

// A 1.2 m cube base (100 kg) with three reaction wheels inside it and a three-joint arm on its
// top face: j1 about z at (0, 0, 0.6); j2 about y 0.5 m above it; j3 about y 0.5 m along l2's
// x; frames ee (0.4 m along l3's x, inside l3's box) and tcp (0.6 m, outside it). Link masses
// 5, 5, 2 kg with CoMs at (0, 0, 0.25), (0.25, 0, 0), (0.2, 0, 0) in their link frames.
// collisions: give l2 and l3 their boxes (l1 and the base always have theirs); l3_hub: a
// 0.6 m sphere around l3's joint, which always holds the top of l1 0.5 m away across l2.
std::string armUrdf(bool collisions = true, const std::string& j1_type = "revolute", bool l3_hub = false) {
  const auto box = [](const char* size, const char* xyz) {
    return std::string("<collision><origin xyz=\"") + xyz + "\"/><geometry><box size=\"" + size +
           "\"/></geometry></collision>";
  };
  const auto inertial = [](double m, const char* xyz, double ixx, double iyy, double izz) {
    std::ostringstream os;
    os << "<inertial><mass value=\"" << m << "\"/><origin xyz=\"" << xyz << "\"/><inertia ixx=\"" << ixx
       << "\" iyy=\"" << iyy << "\" izz=\"" << izz << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    return os.str();
  };
  std::ostringstream u;
  u << "<robot name=\"arm3\">\n"
    << "<link name=\"base\">" << inertial(100, "0 0 0", 24, 24, 24) << box("1.2 1.2 1.2", "0 0 0") << "</link>\n";
  const char* wheel_axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  const char* wheel_xyz[] = {"0.3 0 0", "0 0.3 0", "0 0 -0.3"};
  for (int w = 0; w < 3; ++w) {
    const double I[3] = {w == 0 ? 0.05 : 0.03, w == 1 ? 0.05 : 0.03, w == 2 ? 0.05 : 0.03};
    u << "<link name=\"rotor" << w + 1 << "\">" << inertial(1, "0 0 0", I[0], I[1], I[2]) << "</link>\n"
      << "<joint name=\"rw" << w + 1 << "\" type=\"continuous\"><parent link=\"base\"/><child link=\"rotor" << w + 1
      << "\"/><origin xyz=\"" << wheel_xyz[w] << "\"/><axis xyz=\"" << wheel_axes[w]
      << "\"/><limit effort=\"0.5\" velocity=\"500\"/></joint>\n";
  }
  u << "<link name=\"l1\">" << inertial(5, "0 0 0.25", 0.1, 0.1, 0.01)
    << "<collision><origin xyz=\"0 0 0.25\"/><geometry><cylinder radius=\"0.05\" length=\"0.5\"/></geometry>"
       "</collision></link>\n"
    << "<link name=\"l2\">" << inertial(5, "0.25 0 0", 0.01, 0.1, 0.1) << (collisions ? box("0.5 0.1 0.1", "0.25 0 0") : "")
    << "</link>\n"
    << "<link name=\"l3\">" << inertial(2, "0.2 0 0", 0.005, 0.03, 0.03)
    << (collisions ? box("0.45 0.1 0.1", "0.225 0 0") : "")
    << (l3_hub ? "<collision><geometry><sphere radius=\"0.6\"/></geometry></collision>" : "") << "</link>\n"
    << "<link name=\"ee\"/><link name=\"tcp\"/>\n"
    << "<joint name=\"j1\" type=\"" << j1_type
    << "\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"0 0 0.6\"/><axis xyz=\"0 0 1\"/>"
       "<limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"0.5\"/></joint>\n"
    << "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0 0 0.5\"/>"
       "<axis xyz=\"0 1 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"50\" velocity=\"0.5\"/></joint>\n"
    << "<joint name=\"j3\" type=\"revolute\"><parent link=\"l2\"/><child link=\"l3\"/><origin xyz=\"0.5 0 0\"/>"
       "<axis xyz=\"0 1 0\"/><limit lower=\"-10\" upper=\"10\" effort=\"50\" velocity=\"0.5\"/></joint>\n"
    << "<joint name=\"to_ee\" type=\"fixed\"><parent link=\"l3\"/><child link=\"ee\"/><origin xyz=\"0.4 0 0\"/></joint>\n"
    << "<joint name=\"to_tcp\" type=\"fixed\"><parent link=\"l3\"/><child link=\"tcp\"/><origin xyz=\"0.6 0 0\"/>"
       "</joint>\n"
    << "</robot>\n";
  return u.str();
}

// Forward kinematics of armUrdf written out by hand, independently of rnsplan's: link frames
// in the base frame at (q1, q2, q3).
struct HandKinematics {
  Eigen::Matrix3d R1, R2, R3;
  Eigen::Vector3d p1, p2, p3;
  explicit HandKinematics(const Eigen::Vector3d& q) {
    R1 = Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p1 = Eigen::Vector3d(0, 0, 0.6);
    R2 = R1 * Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitY()).toRotationMatrix();
    p2 = p1 + R1 * Eigen::Vector3d(0, 0, 0.5);
    R3 = R2 * Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitY()).toRotationMatrix();
    p3 = p2 + R2 * Eigen::Vector3d(0.5, 0, 0);
  }
  Eigen::Vector3d ee() const { return p3 + R3 * Eigen::Vector3d(0.4, 0, 0); }
  // System CoM in the base frame: base and rotors fixed in it (rotors at their CoMs).
  Eigen::Vector3d com() const {
    const Eigen::Vector3d rotors = Eigen::Vector3d(0.3, 0, 0) + Eigen::Vector3d(0, 0.3, 0) + Eigen::Vector3d(0, 0, -0.3);
    const Eigen::Vector3d sum = rotors + 5.0 * (p1 + R1 * Eigen::Vector3d(0, 0, 0.25)) +
                                5.0 * (p2 + R2 * Eigen::Vector3d(0.25, 0, 0)) + 2.0 * (p3 + R3 * Eigen::Vector3d(0.2, 0, 0));
    return sum / 115.0;
  }
};

// The base origin in the inertial frame with the CoM held where it is at q = 0, base at the
// origin (attitude identity): p_IB = c(0) - c(q).
Eigen::Vector3d baseShift(const Eigen::Vector3d& q) {
  return HandKinematics(Eigen::Vector3d::Zero()).com() - HandKinematics(q).com();
}

json parseJson(const std::string& text) { return json::parse(text); }

Eigen::Vector3d vector3(const json& j) { return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class NewUser : public ::testing::Test {
 protected:
  NewUser() : dir_(::testing::UnitTest::GetInstance()->current_test_info()->name()) {}

  // A mission on armUrdf (wheels "only" unless edited: any collision-free arm motion, so plans
  // are quick), with the given edits.
  std::string mission(const std::function<void(json&)>& edit, const std::string& urdf_text = armUrdf()) const {
    json m = {{"rnsplan", 1},
              {"name", "arm3"},
              {"robot", {{"urdf", dir_.file("arm3.urdf", urdf_text)}, {"reaction_wheels", {"rw1", "rw2", "rw3"}}}},
              {"environment", json::array()},
              {"tasks", {{{"name", "turn"}, {"goal", {{"joints", {{"j1", 0.3}}}}}}}},
              {"reaction", {{"wheels", "only"}}},
              {"planner", {{"time_limit_s", 600}}}};
    edit(m);
    return dir_.file("arm3.json", m.dump(2));
  }

  std::string out() const { return (dir_.path() / "out").string(); }

  TempDir dir_;
};

// The line of `text` that holds `needle`, or "".
std::string lineWith(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.find(needle) != std::string::npos) return l;
  return "";
}

// The three numbers of the first "[x, y, z]" after `after` in `line`.
Eigen::Vector3d bracketed(const std::string& line, const std::string& after = "") {
  const std::size_t open = line.find('[', line.find(after));
  Eigen::Vector3d v;
  char comma;
  std::istringstream in(line.substr(open + 1));
  in >> v(0) >> comma >> v(1) >> comma >> v(2);
  return v;
}

// ---- 1: where the goal link is --------------------------------------------------------------

TEST_F(NewUser, InspectFramesPlacesEveryLinkByForwardKinematicsAndTheFixedCom) {
  const std::string urdf = dir_.file("arm3.urdf", armUrdf());
  const Eigen::Vector3d q(0.3, 0.4, -0.5);
  const CliRun r = runCli("inspect " + urdf + " --q j1=0.3,j2=0.4,j3=-0.5 --frames --json");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const json facts = parseJson(r.out);
  const HandKinematics fk(q);
  const Eigen::Vector3d shift = baseShift(q);
  EXPECT_LT((vector3(facts["base_pose"]["xyz"]) - shift).norm(), 1e-12);
  bool seen_ee = false, seen_l3 = false;
  for (const json& f : facts["frames"]) {
    if (f["link"] == "ee") {
      seen_ee = true;
      EXPECT_EQ(f["body"], "l3");
      EXPECT_LT((vector3(f["xyz"]) - (shift + fk.ee())).norm(), 1e-12) << f.dump();
    }
    if (f["link"] == "l3") {
      seen_l3 = true;
      // Rz(0.3) Ry(0.4 - 0.5): rpy (0, -0.1, 0.3).
      EXPECT_LT((vector3(f["rpy"]) - Eigen::Vector3d(0.0, -0.1, 0.3)).norm(), 1e-12) << f.dump();
    }
  }
  EXPECT_TRUE(seen_ee && seen_l3) << r.out;

  const CliRun text = runCli("inspect " + urdf + " --q j1=0.3,j2=0.4,j3=-0.5 --frames");
  ASSERT_EQ(text.exit_code, 0) << text.output();
  const std::string ee = lineWith(text.out, "  ee ");
  EXPECT_LT((bracketed(ee, "xyz") - (shift + fk.ee())).norm(), 1e-4) << ee;  // printed to 4 decimals
}

TEST_F(NewUser, CheckAndInspectSayWhereTheGoalLinkStartsAndHowFarTheGoalIs) {
  const Eigen::Vector3d goal(1.9, 2.2, 4.0), q(0.2, 0.3, 0.4);
  const std::string path = mission([&](json& m) {
    m["start"] = {{"joints", {{"j1", q(0)}, {"j2", q(1)}, {"j3", q(2)}}}, {"base_pose", {{"xyz", {1.0, 2.0, 3.0}}}}};
    m["tasks"] = {{{"name", "reach"}, {"goal", {{"link", "ee"}, {"xyz", {goal(0), goal(1), goal(2)}}}}}};
  });
  // The start state defines the CoM: the base is where the mission puts it.
  const Eigen::Vector3d at = Eigen::Vector3d(1.0, 2.0, 3.0) + HandKinematics(q).ee();
  const CliRun check = runCli("check " + path);
  ASSERT_EQ(check.exit_code, 0) << check.output();
  const std::string line = lineWith(check.out, "ee at [");
  EXPECT_LT((bracketed(line) - at).norm(), 1e-4) << line;
  std::ostringstream distance;
  distance << std::fixed;
  distance.precision(4);
  distance << (at - goal).norm() << " m from the goal";
  EXPECT_NE(line.find(distance.str()), std::string::npos) << line << " vs " << distance.str();

  const CliRun inspect = runCli("inspect " + path + " --json");
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output();
  const json g = parseJson(inspect.out)["goal_links"][0];
  EXPECT_EQ(g["task"], "reach");
  EXPECT_LT((vector3(g["xyz"]) - at).norm(), 1e-12);
  EXPECT_NEAR(g["distance_m"].get<double>(), (at - goal).norm(), 1e-12);
}

// ---- 2: links without collision shapes --------------------------------------------------------

TEST_F(NewUser, LinksWithoutCollisionShapesAreNamedWhenThereAreObstacles) {
  const std::string bare = armUrdf(false);
  const std::string with_obstacle = mission(
      [](json& m) { m["environment"] = {{{"name", "wall"}, {"box", {0.1, 2, 2}}, {"pose", {{"xyz", {-2, 0, 0}}}}}}; }, bare);
  const CliRun r = runCli("check " + with_obstacle);
  ASSERT_EQ(r.exit_code, 0) << r.output();  // a warning, not a refusal
  const std::string w = lineWith(r.output(), "no <collision> shape");
  EXPECT_NE(w.find(": l2, l3;"), std::string::npos) << w;  // not the base, l1, or the rotors inside the base
  const std::string without = mission([](json&) {}, bare);
  EXPECT_EQ(runCli("check " + without).output().find("no <collision> shape"), std::string::npos);
}

TEST_F(NewUser, ClearanceWithNothingToCheckIsNotAvailableRatherThanZero) {
  // No obstacle and no self pair (the base, l1 adjacent; l2, l3 without shapes): no distance.
  const std::string path = mission([](json&) {}, armUrdf(false));
  const CliRun r = runCli("plan " + path + " -o " + out());
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.out.find("clearance min n/a m"), std::string::npos) << r.out;
  EXPECT_NE(lineWith(r.out, "turn ").find(" n/a"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.0000"), std::string::npos) << r.out;
  EXPECT_TRUE(parseJson(slurp(out() + "/report.json"))["clearance_m_min"].is_null());
}

// ---- 9: which limit ended the search, and the knob ----------------------------------------------

// A joint goal no search reaches: at j1 = j2 = 0, l2's tip is inside the block. The arm
// starts raised (j2 = -1.5), clear of it.
const json kBlockedGoal = {{"joints", {{"j1", 0.0}, {"j2", 0.0}}}};
void blockGoal(json& m) {
  m["environment"] = {{{"name", "block"}, {"sphere", 0.15}, {"pose", {{"xyz", {0.5, 0.0, 1.1}}}}}};
  m["start"] = {{"joints", {{"j2", -1.5}}}};
  m["tasks"][0]["goal"] = kBlockedGoal;
}

TEST_F(NewUser, BudgetFailureNamesMaxPropagationsAndItsValue) {
  const std::string path = mission([](json& m) {
    blockGoal(m);
    m["planner"]["max_propagations"] = 3000;
  });
  const CliRun r = runCli("plan " + path + " -o " + out() + " --quiet");
  ASSERT_EQ(r.exit_code, 1) << r.output();
  const std::string reason = parseJson(slurp(out() + "/report.json"))["tasks"][0]["reason"];
  EXPECT_NE(reason.find("the work budget ended the search: raise planner.max_propagations (now 3000)"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("a nearer intermediate goal"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("time limit ended"), std::string::npos) << reason;
}

TEST_F(NewUser, TimeLimitFailureNamesTheTimeLimitAndItsValue) {
  // A budget no machine spends in 1 ms: the clock ends this search, whatever the speed.
  const std::string path = mission([](json& m) {
    blockGoal(m);
    m["planner"]["max_propagations"] = 1000000000000LL;
    m["planner"]["time_limit_s"] = 0.001;
  });
  const CliRun r = runCli("plan " + path + " -o " + out() + " --quiet");
  ASSERT_EQ(r.exit_code, 1) << r.output();
  const std::string reason = parseJson(slurp(out() + "/report.json"))["tasks"][0]["reason"];
  EXPECT_NE(reason.find("the time limit ended the search: raise planner.time_limit_s (now 0.001 s)"),
            std::string::npos)
      << reason;
}

TEST_F(NewUser, InspectCallsContinuousBaseJointsWheelCandidates) {
  const CliRun r = runCli("inspect " + dir_.file("arm3.urdf", armUrdf()));
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(lineWith(r.out, "wheel candidates"), "wheel candidates rw1, rw2, rw3") << r.out;
}

// ---- 7: angles that look like degrees -----------------------------------------------------------

TEST_F(NewUser, ContinuousGoalIsWrappedToTheNearestTurnAndSaidSo) {
  const std::string path = mission([](json& m) { m["tasks"][0]["goal"] = {{"joints", {{"j1", 45.0}}}}; },
                                   armUrdf(true, "continuous"));
  const double wrapped = 45.0 - 7.0 * 2.0 * M_PI;  // 1.0177 rad: 45 rad is 7 turns and that
  const CliRun check = runCli("check " + path);
  ASSERT_EQ(check.exit_code, 0) << check.output();
  const std::string note = lineWith(check.out, "note: task \"turn\": continuous joint \"j1\" goal 45 rad");
  ASSERT_FALSE(note.empty()) << check.out;
  EXPECT_NEAR(std::stod(note.substr(note.find("planned as ") + 11)), wrapped, 1e-9) << note;

  const CliRun plan = runCli("plan " + path + " -o " + out());
  ASSERT_EQ(plan.exit_code, 0) << plan.output();
  EXPECT_NE(plan.err.find("planned as"), std::string::npos) << plan.err;
  // The last sample holds j1 within the goal tolerance (0.01 rad) of the wrapped angle.
  const std::string csv = slurp(out() + "/trajectory.csv");
  std::istringstream rows(csv);
  std::string header, row, last;
  std::getline(rows, header);
  while (std::getline(rows, row))
    if (!row.empty()) last = row;
  std::size_t column = 0;
  for (std::size_t at = 0; header.substr(at, header.find(',', at) - at) != "q.j1"; at = header.find(',', at) + 1) ++column;
  std::istringstream cells(last);
  std::string cell;
  for (std::size_t k = 0; k <= column; ++k) std::getline(cells, cell, ',');
  EXPECT_NEAR(std::stod(cell), wrapped, 0.01) << last;
}

TEST_F(NewUser, RpyBeyondPiAndRevoluteGoalsBeyondATurnAreWarnings) {
  const std::string path = mission([](json& m) {
    m["tasks"] = {{{"name", "tilt"}, {"goal", {{"link", "ee"}, {"xyz", {0.9, 0, 1.1}}, {"rpy", {0, 90, 0}}}}},
                  {{"name", "spin"}, {"goal", {{"joints", {{"j3", 7.0}}}}}}};
  });
  const CliRun r = runCli("check " + path);
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.out.find("/tasks/0/goal/rpy: [0, 90, 0] has an angle beyond pi"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/tasks/1/goal/joints/j3: 7 rad is more than a full turn"), std::string::npos) << r.out;
}

// ---- 8: a goal inside a shape -------------------------------------------------------------------

TEST_F(NewUser, GoalInsideAnObstacleOrTheBaseIsRefusedNamingTheShape) {
  const auto goalAt = [&](const std::string& link, const Eigen::Vector3d& xyz) {
    return mission([&](json& m) {
      m["environment"] = {{{"name", "crate"}, {"box", {0.3, 0.3, 0.3}}, {"pose", {{"xyz", {1.0, 0.6, 1.0}}}}}};
      m["tasks"] = {{{"name", "reach"}, {"goal", {{"link", link}, {"xyz", {xyz(0), xyz(1), xyz(2)}}}}}};
    });
  };
  // ee lies inside l3's own box, so l3 would overlap the crate.
  CliRun r = runCli("check " + goalAt("ee", Eigen::Vector3d(1.0, 0.65, 1.05)));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("/tasks/0/goal/xyz: goal of link \"ee\" lies inside obstacle \"crate\""), std::string::npos)
      << r.err;
  // 0.5 m deep in the base: the base moves by at most ~0.25 m while the CoM stays put.
  r = runCli("check " + goalAt("ee", Eigen::Vector3d(0.0, 0.0, 0.1)));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("lies inside the base (link \"base\""), std::string::npos) << r.err;
  // tcp lies outside l3's box: a frame that may sit inside a grasped object is not refused.
  r = runCli("check " + goalAt("tcp", Eigen::Vector3d(1.0, 0.65, 1.05)));
  EXPECT_EQ(r.exit_code, 0) << r.output();
}

// ---- 6: every colliding pair at the start --------------------------------------------------------

TEST_F(NewUser, StartCollisionsAreReportedAllAtOnce) {
  // j2 = 0.5, j3 = 1.0 fold l3 down into the base; the post holds l1, the crate l2.
  const std::string path = mission([](json& m) {
    m["start"] = {{"joints", {{"j2", 0.5}, {"j3", 1.0}}}};
    m["environment"] = {{{"name", "post"}, {"sphere", 0.1}, {"pose", {{"xyz", {0.0, 0.0, 0.85}}}}},
                        {{"name", "crate"}, {"box", {0.1, 0.1, 0.1}}, {"pose", {{"xyz", {0.22, 0.0, 0.98}}}}}};
  });
  const CliRun r = runCli("check " + path);
  EXPECT_EQ(r.exit_code, 2) << r.output();
  const std::string e = r.err;
  EXPECT_NE(e.find("/start: the start state is in collision"), std::string::npos) << e;
  for (const char* pair : {"link \"base\" and link \"l3\"", "link \"l1\" and obstacle \"post\"",
                           "link \"l2\" and obstacle \"crate\""})
    EXPECT_NE(e.find(pair), std::string::npos) << pair << " in " << e;
  // l3 in the base is the start's fault, not the design's: nothing to disable.
  EXPECT_EQ(e.find("disabled_collisions"), std::string::npos) << e;
}

TEST_F(NewUser, StartSelfCollisionsThatTouchByDesignGetTheirDisabledCollisionsLine) {
  CliRun r = runCli("check " + mission([](json&) {}, armUrdf(true, "revolute", true)));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("pairs that touch by design go in /robot/disabled_collisions: [\"l1\", \"l3\"] (colliding in "
                       "all 64 configurations sampled within the joint limits)"),
            std::string::npos)
      << r.err;
  // At q = 0 the hub also reaches into the base, but not with l2 raised: not by design.
  EXPECT_NE(r.err.find("link \"base\" and link \"l3\""), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("[\"base\", \"l3\"]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("move the start joints"), std::string::npos) << r.err;  // for base - l3
  // With l2 raised, only the designed pair collides: nothing to move.
  r = runCli("check " + mission([](json& m) { m["start"] = {{"joints", {{"j2", -1.0}}}}; }, armUrdf(true, "revolute", true)));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("in collision (closest distance"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("): link \"l1\" and link \"l3\"; pairs that touch by design"), std::string::npos) << r.err;
  // Without l2's box, l1 and l3 are neighbours across a link without shapes.
  r = runCli("check " + mission([](json&) {}, armUrdf(false, "revolute", true)));
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.err.find("[\"l1\", \"l3\"] (neighbours across link \"l2\", which has no collision shape)"),
            std::string::npos)
      << r.err;
}

// ---- 11: conditioning in inspect -----------------------------------------------------------------

TEST_F(NewUser, InspectWarnsAboutANearlySingularCouplingAsCheckDoes) {
  // Three revolute joints at the base's CoM about x, y, z whose links spin about their own CoMs
  // with axial inertias 1, 1 and 1e-5 kg m^2: Hbar = diag(1, 1, 1e-5), sigma_min / sigma_max = 1e-5.
  std::ostringstream u;
  u << "<robot name=\"spinners\"><link name=\"base\"><inertial><mass value=\"50\"/>"
       "<inertia ixx=\"10\" iyy=\"10\" izz=\"10\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  const char* moments[] = {"ixx=\"1\" iyy=\"1\" izz=\"1\"", "ixx=\"1\" iyy=\"1\" izz=\"1\"",
                           "ixx=\"1\" iyy=\"1\" izz=\"0.00001\""};
  for (int k = 0; k < 3; ++k)
    u << "<link name=\"s" << k << "\"><inertial><mass value=\"1\"/><inertia " << moments[k]
      << " ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"j" << k
      << "\" type=\"revolute\"><parent link=\"base\"/><child link=\"s" << k << "\"/><axis xyz=\"" << axes[k]
      << "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  u << "</robot>";
  const std::string urdf = dir_.file("spinners.urdf", u.str());
  const CliRun inspect = runCli("inspect " + urdf);
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output();
  EXPECT_NE(inspect.out.find("warning: the joints' coupling is nearly rank-deficient at this configuration "
                             "(sigma_min / sigma_max = 1e-05)"),
            std::string::npos)
      << inspect.out;
  json m = {{"rnsplan", 1}, {"name", "spin"}, {"robot", {{"urdf", urdf}}},
            {"tasks", {{{"name", "a"}, {"goal", {{"joints", {{"j0", 0.1}}}}}}}}};
  const CliRun check = runCli("check " + dir_.file("spin.json", m.dump()));
  ASSERT_EQ(check.exit_code, 0) << check.output();
  EXPECT_NE(check.out.find("warning: the driven joints' coupling is nearly rank-deficient at the start "
                           "(sigma_min / sigma_max = 1e-05)"),
            std::string::npos)
      << check.out;
}

// ---- 10: --dt and large outputs ------------------------------------------------------------------

TEST_F(NewUser, PlanDtOverridesTheSamplePeriod) {
  const CliRun r = runCli("plan " + mission([](json&) {}) + " -o " + out() + " --quiet --dt 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  std::istringstream rows(slurp(out() + "/trajectory.csv"));
  std::string row;
  std::getline(rows, row);  // header
  std::getline(rows, row);
  std::getline(rows, row);
  EXPECT_NEAR(std::stod(row.substr(0, row.find(','))), 0.05, 1e-12) << row;
  EXPECT_EQ(runCli("plan " + mission([](json&) {}) + " --dt 0").exit_code, 2);
}

TEST(LargeOutput, WarnsAboveFiftyMegabytesNamingTheKnobs) {
  Trajectory t;
  t.dt = 0.01;
  t.samples.resize(3);
  t.samples.back().t = 4028.0;
  EXPECT_FALSE(largeOutputWarning(t, std::size_t{50} << 20));
  const std::optional<std::string> w = largeOutputWarning(t, std::size_t{550} << 20);
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("550 MB"), std::string::npos) << *w;
  EXPECT_NE(w->find("4028 s at output.dt 0.01 s"), std::string::npos) << *w;
  EXPECT_NE(w->find("plan --dt"), std::string::npos) << *w;
}

// ---- 5: the solved prefix -------------------------------------------------------------------------

TEST_F(NewUser, LaterFailedTaskKeepsTheSolvedPrefix) {
  const std::string path = mission([](json& m) {
    blockGoal(m);
    m["tasks"] = {{{"name", "first"}, {"goal", {{"joints", {{"j1", 0.3}}}}}},
                  {{"name", "blocked"}, {"goal", kBlockedGoal}}};
    m["planner"]["max_propagations"] = 20000;
  });
  const CliRun r = runCli("plan " + path + " -o " + out());
  ASSERT_EQ(r.exit_code, 1) << r.output();
  const json report = parseJson(slurp(out() + "/report.json"));
  EXPECT_FALSE(report["solved"].get<bool>());
  EXPECT_TRUE(report["tasks"][0]["solved"].get<bool>());
  EXPECT_FALSE(report["tasks"][1]["solved"].get<bool>());
  EXPECT_EQ(report["trajectory_tasks"], json({"first"}));
  EXPECT_NE(r.out.find("the trajectory holds the 1 solved task(s) before \"blocked\""), std::string::npos) << r.out;
  // The trajectory ends at rest where "first" ended, j1 at its goal.
  const json traj = parseJson(slurp(out() + "/trajectory.json"));
  ASSERT_EQ(traj["tasks"].size(), 1u) << traj["tasks"].dump();
  EXPECT_EQ(traj["tasks"][0]["name"], "first");
  std::istringstream rows(slurp(out() + "/trajectory.csv"));
  std::string header, row, last;
  std::getline(rows, header);
  while (std::getline(rows, row))
    if (!row.empty()) last = row;
  const double t_end = std::stod(last.substr(0, last.find(',')));
  const double first_end = report["tasks"][0]["end_s"].get<double>();
  EXPECT_GE(t_end, first_end - 1e-9);
  EXPECT_LT(t_end, first_end + 0.01 + 1e-9);  // the first sample at or after the end (output.dt 0.01)
  EXPECT_TRUE(std::filesystem::exists(out() + "/wheels.csv"));
  // simulate takes the solved part and checks the tasks it holds.
  const CliRun sim = runCli("simulate " + path + " " + out() + "/trajectory.csv");
  EXPECT_EQ(sim.exit_code, 0) << sim.output();
  EXPECT_NE(sim.out.find("task \"first\" joint error"), std::string::npos) << sim.out;
}

// ---- 4: locked joints -----------------------------------------------------------------------------

TEST_F(NewUser, LockedJointsAreFixedAtTheirValueAndCheckSaysWhichJointsMove) {
  const std::string path = mission([](json& m) {
    m["robot"]["locked_joints"] = {{"j3", 0.5}};
    m["start"] = {{"joints", {{"j2", 0.2}}}};
    m["tasks"] = {{{"name", "reach"}, {"goal", {{"link", "ee"}, {"xyz", {0.8, 0.1, 1.1}}}}}};
  });
  const CliRun check = runCli("check " + path);
  ASSERT_EQ(check.exit_code, 0) << check.output();
  EXPECT_NE(check.out.find("robot        arm3: 5 moving joints"), std::string::npos) << check.out;
  EXPECT_EQ(lineWith(check.out, "locked "), "locked       j3=0.5 (fixed: merged into their parent bodies)") << check.out;
  EXPECT_EQ(lineWith(check.out, "driven ").find("j3"), std::string::npos) << check.out;

  // The link frames follow forward kinematics with j3 held at 0.5 (here at j1 = 0.1, j2 = 0.2).
  const CliRun inspect = runCli("inspect " + path + " --q j1=0.1 --frames --json");
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output();
  const json facts = parseJson(inspect.out);
  EXPECT_EQ(facts["dof"].get<int>(), 5);
  const Eigen::Vector3d start(0.0, 0.2, 0.5), q(0.1, 0.2, 0.5);
  const Eigen::Vector3d expected = HandKinematics(start).com() - HandKinematics(q).com() + HandKinematics(q).ee();
  int seen = 0;
  for (const json& f : facts["frames"]) {
    if (f["link"] != "ee") continue;
    ++seen;
    EXPECT_LT((vector3(f["xyz"]) - expected).norm(), 1e-12) << f.dump();
  }
  EXPECT_EQ(seen, 1) << inspect.out;

  // Naming a locked joint elsewhere, an unknown joint, or a value outside the limits: refused.
  const auto refused = [&](const std::function<void(json&)>& edit, const std::string& message) {
    const CliRun r = runCli("check " + mission(edit));
    EXPECT_EQ(r.exit_code, 2) << r.output();
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  refused([](json& m) { m["robot"]["locked_joints"] = {{"j3", 0.5}}, m["start"] = {{"joints", {{"j3", 0.1}}}}; },
          "/start/joints/j3: joint \"j3\" is locked (/robot/locked_joints)");
  refused([](json& m) { m["robot"]["locked_joints"] = {{"j9", 0.5}}; },
          "/robot/locked_joints/j9: no moving joint \"j9\"");
  refused([](json& m) { m["robot"]["locked_joints"] = {{"j2", 2.5}}; },
          "/robot/locked_joints/j2: 2.5 is outside the URDF limits [-2, 2]");
  refused([](json& m) { m["robot"]["locked_joints"] = {{"rw1", 0.0}}; },
          "/robot/reaction_wheels/0: joint \"rw1\" is locked (/robot/locked_joints)");
  refused(
      [](json& m) {
        m["robot"]["locked_joints"] = {{"j1", 0}, {"j2", 0}, {"j3", 0}, {"rw1", 0}, {"rw2", 0}, {"rw3", 0}};
        m["robot"].erase("reaction_wheels");
        m["reaction"]["wheels"] = "off";
        m["tasks"][0]["goal"] = {{"link", "ee"}, {"xyz", {0.9, 0, 1.1}}};
      },
      "/robot/locked_joints: locks every moving joint of robot \"arm3\"");
}

}  // namespace
}  // namespace rnsplan
