// Lie brackets of the Reaction Null-Space distribution D(q) = ker Hbar(q) (PHYSICS.md sec. 2-3):
// whether D is bracket-generating (Chow-Rashevskii: then every configuration of a connected free
// space is reachable with the attitude held at all times) and how expensive moving across D is.
// References: W.-L. Chow 1939 and P. K. Rashevskii 1938 (controllability of driftless systems);
// H. J. Sussmann, "A continuation method for nonholonomic path-finding problems", IEEE CDC 1993
// (bracket expansion of a loop, steering seeds); D. Nenchev, K. Yoshida, Y. Umetani 1988 and
// Nenchev et al., IEEE T-RA 15(6) 1999 (the RNS and its projector P = I - Hbar^+ Hbar).
//
// Coordinates: a subset `joints` of the moving joints (m of them, in the order given) moves; the
// other joints stay at their values in q and their Hbar columns are dropped, so Hbar_J (3 x m) is
// the coupling of the moving subset and D(q) = ker Hbar_J(q), a distribution on R^m. Joint
// coordinates are rad (m for a prismatic joint); brackets of unit fields are then rad per rad^2.
//
// Fields: the bracket of two vectors needs vector *fields*. rnsplan extends a vector b at q to the
// smooth field X_b(q') = P(q') b (the projector is smooth where rank Hbar_J is constant; an SVD
// basis is not: it flips and rotates). The component of [X_a, X_b] across D does not depend on the
// extension (differentiating Hbar X = 0 gives Hbar [X, Y] = DHbar[Y] X - DHbar[X] Y, pointwise in X
// and Y); the component along D does, and only that component.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynamics/workspace.hpp"

namespace rnsplan {

// dHbar[k] = d Hbar / d q_k (3 x n each, k = 0..n-1; base frame, about the moving system CoM;
// kg m^2 per rad, or kg m per m for a prismatic q_k), analytic: the subtree of joint k moves
// rigidly with twist S_k, so a spatial quantity carried by it changes by the cross product with
// S_k, and the CoM moves by (linear momentum of the subtree under S_k) / mass. Runs
// angularCoupling (ws.Hbar, ws.Hbm, ws.composite, ws.com are those at q). dHbar is resized to n
// matrices of 3 x n; reusing it between calls avoids allocation. Throws std::invalid_argument
// when q does not have size n.
void angularCouplingDerivatives(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                std::vector<Matrix3Xd>& dHbar);

// Brackets [X_a, X_b] of the fields X_a(q') = P(q') basis.col(a) (see the file comment), for every
// pair a < b in lexicographic order (0,1), (0,2), ..., (0,p-1), (1,2), ...: an m x p(p-1)/2
// matrix in the coordinates of `joints`, [X, Y] = DY X - DX Y (so the loop X, Y, -X, -Y of time
// eps each moves q by eps^2 [X, Y] + O(eps^3)). basis: m x p, typically in D(q) (a seed for a
// steering function: q_goal - q0 ~ basis v + sum_{a<b} S_ab [X_a, X_b]). dP/dq_k from the
// constant-rank pseudoinverse derivative dP = -(Hbar^+ dHbar P) - (Hbar^+ dHbar P)^T: valid where
// rank Hbar_J is locally constant (generic configurations, and structurally deficient robots such
// as planar arms). Runs angularCouplingDerivatives. Throws std::invalid_argument for a joint index
// out of range or repeated, or a basis without m rows.
Eigen::MatrixXd rnsBrackets(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                            const std::vector<int>& joints, const Eigen::MatrixXd& basis);

// First-level bracket analysis of D at q. With r = rns_dimension, r_H = m - r = rank Hbar_J,
// N (m x r) an orthonormal basis of D and C (m x r_H) one of its orthogonal complement (the row
// space of Hbar_J), the bracket map is
//   A: R^{r(r-1)/2} -> R^{r_H},  A s = C^T sum_{a<b} s_ab [X_a, X_b],  X_a = P N_a,
// from signed loop areas s_ab (rad^2) of the (a, b) coordinate loops along N to the displacement
// across D (rad). A is pointwise (see the file comment) and its singular values do not depend on
// the choice of N or C (a rotation of N acts orthogonally on the pairs a < b).
struct BracketAnalysis {
  int n = 0;              // m: the moving joints analysed
  int rns_dimension = 0;  // r = m - rank Hbar_J
  int span_rank = 0;      // rank of D + first-level brackets = r + rank A (m: bracket-generating at the first level)
  // The r_H-th singular value of A, rad per rad^2: a loop of area s moves q across D by at least
  // sigma_b s in every direction, so crossing a distance d costs loops of area ~ d / sigma_b.
  // 0 when the first-level brackets do not span the directions across D (span_rank < m);
  // +infinity when nothing lies across D (r_H = 0: every joint direction is reactionless).
  double sigma_b = 0.0;
  Eigen::MatrixXd basis;   // N, m x r, orthonormal basis of D (right singular vectors of Hbar_J)
  Eigen::MatrixXd across;  // m x r(r-1)/2: C C^T [X_a, X_b], the brackets of basis' columns across D
};

// Runs rnsBrackets on an orthonormal basis of D (rank of Hbar_J with kCouplingRankTolerance; rank
// of A relative to its bound 2 |dHbar| / sigma_min(Hbar_J), see rns_brackets.cpp). Not for hot
// loops (SVDs, O(m^4) for the brackets). Throws as rnsBrackets.
BracketAnalysis analyzeBrackets(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                const std::vector<int>& joints);

}  // namespace rnsplan
