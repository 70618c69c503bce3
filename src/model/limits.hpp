// rnsplan's limits on input numbers, shared by the URDF loader and the mission parser, each
// with the reason it has (README "Limits" lists them). They keep the work finite (sample
// counts, integration steps) and the geometry within what FCL's double-precision GJK resolves
// (libccd asserts, and aborts the process, on degenerate or astronomically large simplices).
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace rnsplan {

// A closed range [lo, hi] of one kind of number (hi may be +infinity) and why it is the range.
struct NumberRange {
  double lo, hi;
  const char* unit;
  const char* why;

  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

// A number for a message: %g, so 1e308 is "1e+308", not 309 digits.
inline std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// "[0.001, 1] s" or "at least 0.0001 rad/s^2".
inline std::string rangeText(const NumberRange& r) {
  const std::string unit = r.unit[0] ? std::string(" ") + r.unit : "";
  return std::isinf(r.hi) ? "at least " + shortNumber(r.lo) + unit
                          : "[" + shortNumber(r.lo) + ", " + shortNumber(r.hi) + "]" + unit;
}

// "1e-05 s is outside the allowed range, [0.001, 1] s (why)", for InputError messages.
inline std::string outOfRange(double v, const NumberRange& r) {
  return shortNumber(v) + (r.unit[0] ? std::string(" ") + r.unit : "") + " is outside the allowed range, " +
         rangeText(r) + " (" + r.why + ")";
}

namespace limits {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Lengths of collision shapes: box edges, radii, cylinder lengths (URDF and mission).
inline constexpr NumberRange kShapeLength{
    1e-6, 1e4, "m", "below 1 um GJK cannot tell a shape from a point; above 10 km it is no spacecraft's"};
// Mesh scale factors (URDF <mesh scale> and mission mesh scale): 1e-3 converts mm.
inline constexpr NumberRange kMeshScale{
    1e-6, 1e4, "", "a factor outside it collapses the mesh below GJK's resolution or blows it up beyond 10 km"};
// Coordinates of positions: URDF origins, mission poses and goals.
inline constexpr NumberRange kCoordinate{
    -1e6, 1e6, "m", "beyond 1000 km a double resolves positions only to ~1e-10 m, too coarse for clearances"};
// Angles of rpy triples.
inline constexpr NumberRange kAngle{-1e3, 1e3, "rad", "an angle beyond 1000 rad is a unit mistake"};
// Joint positions (start, goals, trajectory CSV): continuous joints have no URDF limits.
inline constexpr NumberRange kJointPosition{
    -1e4, 1e4, "rad (m for prismatic joints)", "beyond 1e4 sin and cos lose 12 digits of an angle"};
// Joint rates of trajectory samples (dq columns of a CSV).
inline constexpr NumberRange kJointRate{
    -1e4, 1e4, "rad/s (m/s for prismatic joints)", "no joint moves faster; larger rates overflow the dynamics"};
// Joint accelerations of trajectory samples (the optional ddq columns of a CSV).
inline constexpr NumberRange kJointSampleAcceleration{
    -1e6, 1e6, "rad/s^2 (m/s^2 for prismatic joints)", "no joint accelerates harder; larger values overflow the dynamics"};
// Base twist components of a motion record (base frame).
inline constexpr NumberRange kBaseTwist{
    -1e4, 1e4, "m/s or rad/s", "no spacecraft base moves faster; larger rates overflow the dynamics"};
// Times of trajectory samples.
inline constexpr NumberRange kSampleTime{
    -1e7, 1e7, "s", "116 days; beyond, a double resolves times only to ~1e-9 s"};
// Smallest time between two trajectory samples: the finest integrator step simulate takes.
inline constexpr double kMinSampleSpacing = 1e-6;  // s
// Joint speeds: a URDF <limit velocity> (0 means not given) and the effective limit after
// /limits/joint_velocity_scale; slower joints make one maneuver take days and millions of samples.
inline constexpr NumberRange kJointSpeed{
    1e-4, kInfinity, "rad/s (m/s for prismatic joints)", "slower, one radian takes hours and millions of samples"};
// Fraction of the URDF velocity limits.
inline constexpr NumberRange kVelocityScale{1e-4, 1.0, "", "a fraction of the URDF velocity limits; below 1e-4 "
                                                           "one radian takes hours and millions of samples"};
// Joint accelerations.
inline constexpr NumberRange kJointAcceleration{
    1e-4, kInfinity, "rad/s^2 (m/s^2 for prismatic joints)", "lower, a maneuver takes hours and millions of samples"};
inline constexpr NumberRange kJointJerk{
    1e-4, kInfinity, "rad/s^3 (m/s^3 for prismatic joints)", "lower, every start and stop takes hours"};
// Sample period of the exported trajectory.
// Above, the plan's own check refuses samples too coarse to hold the attitude (a 2 s period
// on servicer7); the bound keeps a period such as 1e300 s from making a one-row trajectory.
inline constexpr NumberRange kOutputDt{
    1e-3, 10.0, "s", "1 kHz is finer than any joint servo needs; a maneuver sampled every 10 s has only a few samples"};
// Clearance padding, when not 0: the planner spaces its collision checks along a path by at most
// the padding (planners/mission_planner.cpp), so a padding of 1e-12 m means endless checks.
inline constexpr NumberRange kPadding{
    1e-4, 1.0, "m", "0 or at least 0.1 mm: collision checks are spaced by the padding; more than 1 m hides the robot"};

// The springs and dampers of a flexible base (/base/flexible) and gravity (/gravity_m_s2).
inline constexpr NumberRange kBaseStiffness{
    0.0, 1e9, "N/m or N m/rad", "stiffer, the base vibrates faster than any integrator step resolves"};
inline constexpr NumberRange kBaseDamping{
    0.0, 1e7, "N s/m or N m s/rad", "more damping makes the base ODE too stiff for explicit RK4"};
inline constexpr NumberRange kGravity{-100.0, 100.0, "m/s^2", "10 g; more is a unit mistake"};
// rnsplan control: P gains, the simulated time and the RK4 step (at most 2e6 steps in all).
inline constexpr NumberRange kControlGain{
    1e-6, 1e7, "N m/rad (N/m)", "a stiffer servo needs an integrator step below the smallest allowed"};
inline constexpr NumberRange kControlDuration{1e-3, 600.0, "s", "ten minutes of simulated motion is plenty"};
inline constexpr NumberRange kControlStep{1e-5, 1e-2, "s", "coarser than 10 ms RK4 misses a 5 Hz base; finer is slow"};
inline constexpr double kMaxControlSteps = 2e6;

// Numbers plan writes into trajectory.csv (and again into trajectory.json): samples x columns.
// About 18 bytes each in the CSV and 2.5 times that in the JSON, whose document tree takes ~60
// bytes per number in memory before it is written: 2e7 numbers are ~0.4 GB of CSV, ~1 GB of
// JSON and ~1.2 GB of memory. The duration is known once the plan is timed: the bound is
// checked then, before the samples are computed (checkTrajectorySize, trajectory/export.hpp).
inline constexpr double kMaxOutputNumbers = 2e7;

}  // namespace limits
}  // namespace rnsplan
