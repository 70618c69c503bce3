// Identification from a periodic excitation record without the errors-in-variables bias: the
// joint channels denoised by a fit to the period's harmonics (and the uncertainty that leaves
// in the estimate), the measured twist's noise compensated and weighted (estimateFromFittedRecord).
//
// Why: the momentum regressor is built from the measured q and dq, so their noise is in the
// regressor itself (errors-in-variables), and ordinary least squares on Y(q_noisy, dq_noisy)
// is biased by the noise power (docs/identify.md measures it: -1 % of the payload mass at 1 %
// noise, quadratic in the noise). An excitation from `identify --design` is a finite Fourier
// series of known base frequency, so each joint's q and dq are fitted together by weighted least
// squares to the harmonics 0..H of the period, with dq the analytic derivative of the same series
// (Swevers, Ganseman, Tukel, De Schutter & Van Brussel, "Optimal robot excitation and
// identification", IEEE T-RA 13(5) 1997, sec. V: periodic excitation, frequency-domain
// averaging, analytic derivatives). The weights are the inverse residual sd of each channel's
// own fit (q alone, dq alone). The fitted series replaces q and dq in the regressor: their white
// noise, the source of the bias, is gone, and what is left is the error of the 2H + 1
// coefficients per joint, common to all samples. That error does not show in the residual, so
// the estimate's covariance gets it added: S C S^T, C the coefficients' covariance (block
// diagonal, joints' noises independent), S = d beta / d coefficients
// = -(W_1^T W_1)^-1 W_1^T d r / d coefficients, r the momentum residual (first-order
// propagation; d r / d q by central differences, d r / d dq exact, r is affine in dq).
#pragma once

#include <vector>

#include "identify/inertial_identification.hpp"

namespace rnsplan {

// Row of the harmonic basis at time t: (1, cos w t, sin w t, ..., cos H w t, sin H w t), or its
// time derivative, w = 2 pi / period.
Eigen::RowVectorXd harmonicRow(double t, double period_s, int harmonics, bool derivative);

struct PeriodicFit {
  double period_s = 0.0;
  int harmonics = 0;
  Eigen::MatrixXd coefficients;            // (2H + 1) x joints, harmonicRow order
  std::vector<Eigen::MatrixXd> covariance;  // per joint, (2H + 1) x (2H + 1); empty for a joint kept as recorded
  std::vector<bool> fitted;                 // per joint: false when it does not move (a wheel at rest)
  Eigen::VectorXd q_residual_sd, dq_residual_sd;  // per joint, about the joint fit
};

// Throws std::invalid_argument for a period that is not positive, harmonics < 1, or fewer
// samples than 2 (2H + 1).
PeriodicFit fitPeriodicJoints(const std::vector<MotionSample>& samples, double period_s, int harmonics);

// The samples with q and dq of every fitted joint replaced by the series (the twist as recorded).
std::vector<MotionSample> withFittedJoints(const PeriodicFit& fit, const std::vector<MotionSample>& samples);

// Noise variance of each twist component (v_B, w_B) from second differences of the record,
// mean((x_k+1 - 2 x_k + x_k-1)^2) / 6 (white noise of variance s^2 gives 6 s^2; a smooth signal
// sampled finely adds little: the variate-difference method, Tintner 1940).
Vector6d twistNoiseVariance(const std::vector<MotionSample>& samples);

// The estimate from a periodic record, in two passes on the fitted samples. The twist, measured,
// stays in the regressor; it is linear there, W_k = W_k(q, dq, 0) + sum_i nu0_i G_ki (G_ki the
// regressor of unit twist component i), so its white noise of variance s_i^2 (twistNoiseVariance)
// biases the normal equations by exactly E[dW^T dW] = sum_k,i s_i^2 G_ki^T G_ki (and likewise
// W^T y), which bias-compensated least squares removes (estimateParameters' NormalEquationBias;
// Stoica & Soderstrom, Int. J. Control 35(3) 1982). Pass 1 unweighted; pass 2 weights each
// sample's six rows by C_k^-1/2, C_k = A_k diag(s^2) A_k^T the covariance the twist noise gives
// its momentum residual, A_k = d mu / d nu0 at pass 1's estimate (generalized least squares,
// Aitken 1935, with the effective variance of noisy regressors, Orear, Am. J. Phys. 50(10) 1982).
// The covariance is pass 2's plus S C S^T (above), rows weighted alike, when the record excites
// every combination.
ParameterEstimate estimateFromFittedRecord(const RobotModel& model, Workspace& ws, const IdentifiableSet& set,
                                           const IdentificationProblem& problem, const PeriodicFit& fit,
                                           const std::vector<MotionSample>& samples);

}  // namespace rnsplan
