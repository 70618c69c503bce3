// Steering function for the driftless RNS system dq_a = Pi(q) v(t) (PHYSICS.md sec. 3): an exact
// local connection between two configurations of the driven joints with zero attitude change.
//
// Method (Sussmann 1993; Divelbiss & Wen, IEEE T-RA 13(3), 1997): the control is a short Fourier
// series v(t) = sum_m phi_m(t) lambda_m on t in [0, 1] (phi = 1, sin 2 pi k t, cos 2 pi k t,
// k = 1..H), the endpoint map F(lambda) = q_a(1) is integrated by RK4, its Jacobian dF/dlambda
// comes from the variational equation Z' = (d f / d q) Z + Pi Phi integrated alongside, and
// F(lambda) = target is solved by Levenberg-Marquardt (damped minimum-norm Newton steps keep the
// control small, i.e. the loops short). Why this method: the distribution is bracket-generating,
// so the endpoint map has full rank at a generic non-zero control, and the Newton solve needs no
// knowledge of the brackets beyond that; a control of only the constant term PiDelta plus small
// deterministic pseudo-random harmonics is such a generic seed (lambda = 0 is a singular control:
// dF/dlambda there has rank dim D only). But where the brackets are weak (a light arm on a heavy
// spacecraft) a gap across D needs loops of area ~ gap / sigma_b, radians in size, and Newton
// from small loops can stall long before it grows them. So a closure (the one connection a
// search needs, e.g. from where the task controller stalled to the goal) that the first seed
// does not connect is tried once more from the loops of the first-order bracket expansion of
// the gap (bracketSeed). The seed is a function of the endpoints alone, so a
// steer is a pure function of (from, to): the search may ask for the same connection twice, or in
// reverse (a driftless path run backwards stays in the RNS), and gets the same path.
//
// The solve runs on a coarse grid (kCoarseSteps RK4 steps); the path that is returned is the same
// control integrated on a fine grid (every RK4 step moves no robot point by more than `step`, so
// that collision checks at the nodes are safe, rns_system.hpp) and its endpoint is polished onto
// the target by chord-Newton steps with the coarse Jacobian, to ~1e-10 rad.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planners/rns_system.hpp"

namespace rnsplan {

struct SteeringOptions {
  int harmonics = 2;         // H: sine/cosine pairs per joint in the control
  int max_iterations = 40;   // Levenberg-Marquardt iterations on the coarse grid
  int attempts = 1;          // seeds tried before giving up
  double step = 0.01;        // largest point displacement per fine RK4 step, m
  int max_fine_steps = 4000; // longer paths are refused (the connection is not local)
};

// One steered connection: driven joints at the fine nodes and their rates dq_a/dt at the nodes,
// t in [0, 1] with nodes at k / (nodes.size() - 1).
struct SteeredPath {
  std::vector<Eigen::VectorXd> nodes, rates;
  SteeredPath reversed() const;
};

class RnsSteering {
 public:
  RnsSteering(const RnsSystem& system, SteeringOptions options);

  // Connects from -> to (driven joints). False when the solve does not converge or the path is
  // longer than options.max_fine_steps steps. work += RK4 steps spent (a step of the
  // variational system counts as 1 + 2 n_a steps: two field evaluations per column of d f / d q).
  // closure: also try the bracket-expansion seed when the first fails.
  bool steer(RnsScratch& s, const Eigen::VectorXd& from, const Eigen::VectorXd& to, SteeredPath& out,
             std::uint64_t& work, bool closure = false) const;

  const SteeringOptions& options() const { return options_; }

  // Pure RNS (no compensators, no wheel share): sets the harmonics of lambda (columns 1..2H) to
  // loops that move `from` by `across` (a displacement across the RNS) to first order in the
  // brackets (rns_brackets.hpp); false where the brackets give none. steer() seeds closures with it.
  bool bracketSeed(RnsScratch& s, const Eigen::VectorXd& from, const Eigen::VectorXd& across,
                   Eigen::MatrixXd& lambda) const;

  // Endpoint of the control lambda from x0 on `steps` RK4 steps; with Z, also dF/dlambda
  // (n_a x n_a (2H+1)). With nodes, also the states and rates at the nodes.
  Eigen::VectorXd integrate(RnsScratch& s, const Eigen::VectorXd& x0, const Eigen::MatrixXd& lambda, int steps,
                            Eigen::MatrixXd* Z, SteeredPath* nodes) const;

 private:
  void basis(double t, Eigen::VectorXd& phi) const;  // phi(t), 2H + 1 values

  const RnsSystem& system_;
  SteeringOptions options_;
};

}  // namespace rnsplan
