// Random spacecraft-like robots for the reach benchmark (bench/make_reachable_missions.cpp):
// a massive box base with one revolute arm and, for some seeds, a short revolute boom on another
// face, so the tree branches at the base. Every joint is revolute with limits, every link has
// mass and collision geometry (a cylinder with a rounded tip, or a box), and the arm ends in a
// massless tool frame "arm_ee". The numbers are drawn from the seed only (std::mt19937_64, whose
// sequence the C++ standard fixes), so a seed gives the same URDF on every machine.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace rnsplan::bench {

// Uniform and normal draws from std::mt19937_64 by fixed formulas (the standard's
// distributions may differ between library implementations; these do not).
class Rng {
 public:
  explicit Rng(std::seed_seq& seeds) : engine_(seeds) {}
  double uniform(double lo, double hi);  // [lo, hi)
  int integer(int lo, int hi);           // {lo, ..., hi}
  double normal();                       // standard normal (Box-Muller)

 private:
  std::mt19937_64 engine_;
};

// A random robot of `dof` revolute joints (7..9): arm joints arm_j1.., boom joints boom_j1..
// (0 to 2 of them, at least 6 joints on the arm). `attempt` perturbs the draw (the caller
// retries when a robot's zero configuration is in self-collision). The returned URDF names
// the robot `name` and documents the rule and the seed in its header comment.
std::string randomSpacecraftUrdf(const std::string& name, std::uint64_t seed, int dof, int attempt);

}  // namespace rnsplan::bench
