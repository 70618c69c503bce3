// Argument checks at the entry of the public algorithms (the habit of Pinocchio's
// PINOCCHIO_CHECK_ARGUMENT_SIZE): a vector of the wrong size or an index out of range is a
// programming error of the caller and throws std::invalid_argument naming the function, the
// argument, the expected and the given value, in every build type. The success path is one
// integer comparison: the message is built (and allocated) only when the check fails.
#pragma once

#include <Eigen/Core>

#include "model/robot_model.hpp"

namespace rnsplan {

// Throw the std::invalid_argument of the checks below (out of line, so that the inlined checks
// stay a comparison and a call).
[[noreturn]] void throwArgumentSize(const char* function, const char* argument, Eigen::Index given,
                                    Eigen::Index expected, const char* expected_as);
[[noreturn]] void throwJointVectorSize(const RobotModel& model, const char* function, const char* argument,
                                       Eigen::Index given);
[[noreturn]] void throwIndexRange(const char* function, const char* argument, Eigen::Index given,
                                  Eigen::Index count, const char* counted);

// "function: argument has size given, expected expected (expected_as)".
inline void checkArgumentSize(const char* function, const char* argument, Eigen::Index given, Eigen::Index expected,
                              const char* expected_as) {
  if (given != expected) throwArgumentSize(function, argument, given, expected, expected_as);
}

// A joint-space vector (q, dq, ddq, tau): one entry per moving joint of `model`.
inline void checkJointVector(const RobotModel& model, const char* function, const char* argument,
                             Eigen::Index given) {
  if (given != model.numJoints()) throwJointVectorSize(model, function, argument, given);
}

// An index into `count` things: "function: argument is given, expected 0 .. count - 1 (counted)".
inline void checkIndex(const char* function, const char* argument, Eigen::Index given, Eigen::Index count,
                       const char* counted) {
  if (given < 0 || given >= count) throwIndexRange(function, argument, given, count, counted);
}

}  // namespace rnsplan
