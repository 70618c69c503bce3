// Argument checks on entry to the public dynamics functions (src/model/argument_checks.hpp): a
// joint vector of the wrong size, a frame index out of range or a workspace made for another robot
// throws std::invalid_argument whose message names the function, the argument, the expected and
// the given size, in every build type. One test per function family, on a random tree of 7 moving
// joints; each wrong vector is one entry short or long, the smallest mistake there is.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "dynamics/crba.hpp"
#include "dynamics/flexible_base.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "dynamics/rns.hpp"
#include "dynamics/rns_brackets.hpp"
#include "model/urdf_loader.hpp"
#include "random_robot.hpp"

namespace rnsplan {
namespace {

using Eigen::VectorXd;

// The message of the std::invalid_argument that call() throws ("" and a failure if none).
std::string invalidArgumentMessage(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

// call() throws naming `function`, `argument`, the size given and the size expected.
void expectSizeError(const std::function<void()>& call, const std::string& function, const std::string& argument,
                     long given, long expected) {
  const std::string message = invalidArgumentMessage(call);
  const std::string head = function + ": " + argument + " has size " + std::to_string(given) + ", expected " +
                           std::to_string(expected);
  EXPECT_EQ(message.rfind(head, 0), 0u) << "expected it to start with: " << head << "\ngot: " << message;
}

class ArgumentChecks : public ::testing::Test {
 protected:
  static RobotModel randomModel(int joints) {
    test::RandomRobotSpec spec;
    spec.moving_joints = joints;
    return loadUrdfString(test::randomRobot(11, spec).urdf, "random.urdf");
  }

  const RobotModel model_ = randomModel(7);
  const int n_ = model_.numJoints();
  Workspace ws_{model_};
  const VectorXd q_ = VectorXd::Constant(n_, 0.2), dq_ = VectorXd::Constant(n_, 0.1);
  const VectorXd short_ = VectorXd::Zero(n_ - 1), long_ = VectorXd::Zero(n_ + 1);
};

TEST_F(ArgumentChecks, RightSizesPass) {
  // The checks reject nothing valid: every family once with the right sizes.
  EXPECT_NO_THROW(forwardKinematics(model_, ws_, q_));
  EXPECT_NO_THROW(crba(model_, ws_, q_));
  EXPECT_NO_THROW(rnea(model_, ws_, q_, Vector6d::Zero(), dq_, Vector6d::Zero(), dq_));
  EXPECT_NO_THROW(rnsProjector(model_, ws_, q_));
  EXPECT_NO_THROW(generalizedJacobian(model_, ws_, q_, static_cast<int>(model_.frames().size()) - 1));
  FreeFloatingState x;
  x.q = q_, x.dq = dq_;
  EXPECT_NO_THROW(forwardDynamics(model_, ws_, x, dq_));
}

TEST_F(ArgumentChecks, KinematicsChecksQAndTheFrame) {
  expectSizeError([&] { forwardKinematics(model_, ws_, short_); }, "forwardKinematics", "q", n_ - 1, n_);
  forwardKinematics(model_, ws_, q_);
  const int frames = static_cast<int>(model_.frames().size());
  const std::string m = invalidArgumentMessage([&] { framePoseInBase(model_, ws_, frames); });
  EXPECT_EQ(m.rfind("framePoseInBase: frame is " + std::to_string(frames) + ", expected 0 .. " +
                        std::to_string(frames - 1),
                    0),
            0u)
      << m;
  EXPECT_THROW(bodyPoseInBase(ws_, -1), std::invalid_argument);
}

TEST_F(ArgumentChecks, MassMatrixChecksQ) {
  expectSizeError([&] { crba(model_, ws_, long_); }, "crba", "q", n_ + 1, n_);
  // The message says what the size counts: the robot's moving joints.
  const std::string m = invalidArgumentMessage([&] { crba(model_, ws_, long_); });
  EXPECT_NE(m.find("one entry per moving joint of robot \"" + model_.name() + "\""), std::string::npos) << m;
}

TEST_F(ArgumentChecks, InverseDynamicsChecksEveryJointVector) {
  const Vector6d z = Vector6d::Zero();
  expectSizeError([&] { rnea(model_, ws_, short_, z, dq_, z, dq_); }, "rnea", "q", n_ - 1, n_);
  expectSizeError([&] { rnea(model_, ws_, q_, z, long_, z, dq_); }, "rnea", "dq", n_ + 1, n_);
  expectSizeError([&] { rnea(model_, ws_, q_, z, dq_, z, short_); }, "rnea", "ddq", n_ - 1, n_);
  VectorXd tau;
  expectSizeError([&] { zeroMomentumInverseDynamics(model_, ws_, q_, short_, dq_, tau); },
                  "zeroMomentumInverseDynamics", "dq", n_ - 1, n_);
  expectSizeError([&] { zeroMomentumInverseDynamics(model_, ws_, q_, dq_, long_, tau); },
                  "zeroMomentumInverseDynamics", "ddq", n_ + 1, n_);
}

TEST_F(ArgumentChecks, ForwardDynamicsChecksTheStateAndTau) {
  FreeFloatingState x;
  x.q = q_, x.dq = short_;
  expectSizeError([&] { forwardDynamics(model_, ws_, x, dq_); }, "forwardDynamics", "x.dq", n_ - 1, n_);
  expectSizeError([&] { stepFreeFloating(model_, ws_, x, dq_, 1e-3); }, "stepFreeFloating", "x.dq", n_ - 1, n_);
  x.dq = dq_;
  expectSizeError([&] { forwardDynamics(model_, ws_, x, long_); }, "forwardDynamics", "tau", n_ + 1, n_);
  x.q = long_;
  expectSizeError([&] { stepFreeFloating(model_, ws_, x, dq_, 1e-3); }, "stepFreeFloating", "x.q", n_ + 1, n_);
}

TEST_F(ArgumentChecks, MomentumAndCouplingCheckQAndDq) {
  expectSizeError([&] { angularCoupling(model_, ws_, short_); }, "angularCoupling", "q", n_ - 1, n_);
  expectSizeError([&] { rnsProjector(model_, ws_, long_); }, "rnsProjector", "q", n_ + 1, n_);
  expectSizeError([&] { rnsBasis(model_, ws_, short_); }, "rnsBasis", "q", n_ - 1, n_);
  angularCoupling(model_, ws_, q_);
  expectSizeError([&] { baseAngularVelocity(ws_, long_); }, "baseAngularVelocity", "dq", n_ + 1, n_);
  expectSizeError([&] { totalMomentum(ws_, Vector6d::Zero(), short_); }, "totalMomentum", "dq", n_ - 1, n_);
  const JointPath wrong_path = [&](double, VectorXd& q, VectorXd& dq) { q = q_, dq = short_; };
  expectSizeError([&] { integrateBaseAttitude(model_, ws_, wrong_path, 0.0, 1.0, 2, Eigen::Quaterniond::Identity()); },
                  "integrateBaseAttitude", "dq from path", n_ - 1, n_);
}

TEST_F(ArgumentChecks, BracketsCheckQJointsAndBasis) {
  std::vector<Matrix3Xd> dHbar;
  expectSizeError([&] { angularCouplingDerivatives(model_, ws_, short_, dHbar); }, "angularCouplingDerivatives", "q",
                  n_ - 1, n_);
  expectSizeError([&] { analyzeBrackets(model_, ws_, long_, {0, 1}); }, "analyzeBrackets", "q", n_ + 1, n_);
  expectSizeError([&] { rnsBrackets(model_, ws_, q_, {0, 1, 2}, Eigen::MatrixXd::Identity(2, 2)); }, "rnsBrackets",
                  "basis.rows()", 2, 3);
  const std::string out_of_range = invalidArgumentMessage([&] { analyzeBrackets(model_, ws_, q_, {0, n_}); });
  EXPECT_EQ(out_of_range.rfind("analyzeBrackets: an entry of joints is " + std::to_string(n_), 0), 0u) << out_of_range;
  const std::string repeated = invalidArgumentMessage([&] { rnsBrackets(model_, ws_, q_, {1, 1}, Eigen::MatrixXd::Identity(2, 2)); });
  EXPECT_EQ(repeated.rfind("rnsBrackets: joints lists joint 1 twice", 0), 0u) << repeated;
}

TEST_F(ArgumentChecks, JacobiansCheckQAndTheFrame) {
  expectSizeError([&] { baseTwistMap(model_, ws_, short_); }, "baseTwistMap", "q", n_ - 1, n_);
  expectSizeError([&] { generalizedJacobian(model_, ws_, long_, 0); }, "generalizedJacobian", "q", n_ + 1, n_);
  const std::string m = invalidArgumentMessage([&] { generalizedJacobian(model_, ws_, q_, -1); });
  EXPECT_EQ(m.rfind("generalizedJacobian: frame is -1, expected 0 .. ", 0), 0u) << m;
}

TEST_F(ArgumentChecks, AWorkspaceOfAnotherRobotIsRefused) {
  const RobotModel other = randomModel(9);
  Workspace other_ws(other);
  expectSizeError([&] { crba(model_, other_ws, q_); }, "crba", "ws (its moving joints)", 9, n_);
  expectSizeError([&] { rnsProjector(model_, other_ws, q_); }, "rnsProjector", "ws (its moving joints)", 9, n_);
  expectSizeError([&] { compositeInertias(model_, other_ws); }, "compositeInertias", "ws (its moving joints)", 9, n_);
}

TEST_F(ArgumentChecks, FlexibleBaseChecksItsVectors) {
  FlexibleBaseSpec spec;
  spec.springs = {{BaseCoordinate::Yaw, 100.0, 1.0}, {BaseCoordinate::X, 100.0, 1.0}};
  const RobotModel flex = flexibleBaseModel(model_, spec, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const std::vector<FlexibleBaseSpec::Spring> springs = flexibleCoordinates(spec);
  Workspace ws(flex);
  const int N = flex.numJoints();
  ASSERT_EQ(N, n_ + 2);
  const VectorXd zero = VectorXd::Zero(N);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  expectSizeError([&] { fixedRootInverseDynamics(flex, ws, zero, zero, q_, g); }, "fixedRootInverseDynamics", "ddq",
                  n_, N);
  FlexibleState x{zero, zero};
  expectSizeError([&] { flexibleForwardDynamics(flex, ws, springs, g, x, zero); }, "flexibleForwardDynamics", "tau",
                  N, n_);
  x.dq = q_;
  expectSizeError([&] { flexibleForwardDynamics(flex, ws, springs, g, x, q_); }, "flexibleForwardDynamics", "x.dq",
                  n_, N);
  expectSizeError([&] { staticDeflection(flex, ws, springs, g, zero); }, "staticDeflection", "q_joints", N, n_);
}

}  // namespace
}  // namespace rnsplan
