// The failure side of the argument checks: the messages of std::invalid_argument.
#include "model/argument_checks.hpp"

#include <stdexcept>
#include <string>

namespace rnsplan {

void throwArgumentSize(const char* function, const char* argument, Eigen::Index given, Eigen::Index expected,
                       const char* expected_as) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " + std::to_string(given) +
                              ", expected " + std::to_string(expected) + " (" + expected_as + ")");
}

void throwJointVectorSize(const RobotModel& model, const char* function, const char* argument, Eigen::Index given) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " + std::to_string(given) +
                              ", expected " + std::to_string(model.numJoints()) +
                              " (one entry per moving joint of robot \"" + model.name() + "\")");
}

void throwIndexRange(const char* function, const char* argument, Eigen::Index given, Eigen::Index count,
                     const char* counted) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " is " + std::to_string(given) +
                              (count > 0 ? ", expected 0 .. " + std::to_string(count - 1)
                                         : std::string(", but there is none")) +
                              " (" + counted + ")");
}

}  // namespace rnsplan
