// Test fixtures shared by the model and dynamics tests: a generator of random valid URDF trees
// (fixed seed, std::mt19937) and access to the robots shipped in robots/<name>/<name>.urdf.
//
// A random robot is a tree rooted at link "base" with
//   - moving joints "j<k>" (revolute, continuous or prismatic, random unit axis, random origin
//     xyz + rpy) whose child links "l<k>" always have mass,
//   - fixed joints "k<k>" to massive links "f<k>" (exercising the fixed-joint merge),
//   - fixed joints "m<k>" to massless frame links "e<k>" (no <inertial>),
// every link's parent drawn at random among the links made before it (so the tree branches),
// joint numbers shuffled (so sibling order depends on natural sorting: "j2" before "j10") and
// the XML elements written in shuffled order. Inertias are built from principal moments
// I1 = b + c, I2 = a + c, I3 = a + b (a, b, c > 0 second moments of the mass distribution, which
// satisfy the triangle inequality by construction) rotated by a random rotation, and placed at a
// random inertial origin (xyz + rpy). Such a robot always loads: every moving joint moves mass.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.hpp"

namespace rnsplan::test {

struct RandomRobotSpec {
  int moving_joints = 8;
  int massive_fixed_links = 2;   // fixed joint + link with <inertial>: merged into the parent body
  int massless_frames = 2;       // fixed joint + link without <inertial>
  double prismatic_fraction = 0.2;
  double continuous_fraction = 0.2;  // the rest are revolute
};

// What the generator wrote, for tests that need the tree independently of the loader.
struct RandomLink {
  std::string name;         // "base", "l<k>", "f<k>", "e<k>"
  std::string parent_link;  // empty for the base
  std::string joint_name;   // empty for the base
  std::string joint_type;   // URDF type: "revolute", "continuous", "prismatic", "fixed"
  bool has_mass = false;
};

struct RandomRobot {
  std::string urdf;
  std::vector<RandomLink> links;  // in creation order (parents before children); links[0] = base
};

RandomRobot randomRobot(std::uint32_t seed, const RandomRobotSpec& spec = {});

// A URDF file name of a shipped robot: RNSPLAN_SOURCE_DIR "/robots/<name>/<name>.urdf".
std::string shippedRobotPath(const std::string& name);

// The shipped robot. A missing or broken file throws (InputError naming the path), so the test
// that needs it fails instead of passing without it.
RobotModel loadShippedRobot(const std::string& name);

// A 100 kg box base with five axisymmetric rotors "w0".."w4" (continuous joints through their
// CoMs, along their symmetry axes, in five different directions, no limits): turning a rotor
// moves no mass, so Hbar is constant and the 2-D RNS is integrable.
std::string symmetricRotorsUrdf();

// The four robots the project ships.
inline const std::vector<std::string>& shippedRobotNames() {
  static const std::vector<std::string> names{"planar3", "ets7", "servicer7", "dual7"};
  return names;
}

}  // namespace rnsplan::test
