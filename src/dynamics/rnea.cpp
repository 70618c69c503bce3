// RNEA: outward pass for velocities and accelerations, inward pass for forces.
#include "dynamics/rnea.hpp"

#include "dynamics/crba.hpp"
#include "dynamics/kinematics.hpp"

namespace rnsplan {

const Eigen::VectorXd& rnea(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                            const Vector6d& nu0, const Eigen::VectorXd& dq, const Vector6d& dnu0,
                            const Eigen::VectorXd& ddq) {
  checkWorkspace(model, ws, "rnea");
  checkJointVector(model, "rnea", "q", q.size());
  checkJointVector(model, "rnea", "dq", dq.size());
  checkJointVector(model, "rnea", "ddq", ddq.size());
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  ws.v[0] = nu0;
  ws.a[0] = dnu0;
  for (int i = 1; i < model.numBodies(); ++i) {
    const int j = i - 1, p = model.body(i).parent;
    const Vector6d s = ws.S.col(j);
    ws.v[i] = ws.v[p] + s * dq(j);
    // S is fixed in body i, so dS/dt = v_i x S (Featherstone eq. 2.39).
    ws.a[i] = ws.a[p] + s * ddq(j) + crossMotion(ws.v[i], s) * dq(j);
  }
  for (int i = 0; i < model.numBodies(); ++i) {
    const RigidInertia& I = ws.body_inertia[i];
    ws.f[i] = I * ws.a[i] + crossForce(ws.v[i], I * ws.v[i]);
  }
  for (int i = model.numBodies() - 1; i > 0; --i) {
    ws.generalized_force(6 + i - 1) = ws.S.col(i - 1).dot(ws.f[i]);
    ws.f[model.body(i).parent] += ws.f[i];
  }
  ws.generalized_force.head<6>() = ws.f[0];
  return ws.generalized_force;
}

}  // namespace rnsplan
