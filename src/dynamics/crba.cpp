// Composite inertias and the generalized inertia matrix (Featherstone 2008, Table 6.2, with
// the floating base of sec. 9.2), everything about the base origin in base coordinates.
#include "dynamics/crba.hpp"

#include "dynamics/kinematics.hpp"

namespace rnsplan {

void compositeInertias(const RobotModel& model, Workspace& ws) {
  checkWorkspace(model, ws, "compositeInertias");
  for (int i = 0; i < model.numBodies(); ++i) {
    const MassProperties& mp = model.body(i).inertia;
    const Eigen::Matrix3d& R = ws.R_0B[i];
    ws.body_inertia[i] = RigidInertia::fromCom(mp.mass, ws.p_0B[i] + R * mp.com,
                                               R * mp.inertia_com * R.transpose());
    ws.composite[i] = ws.body_inertia[i];
  }
  // Children have larger indices than their parents: one backward sweep accumulates subtrees.
  for (int i = model.numBodies() - 1; i > 0; --i) ws.composite[model.body(i).parent] += ws.composite[i];
  ws.mass = ws.composite[0].m;
  ws.com = ws.composite[0].com();
}

void baseInertiaRows(const RobotModel& model, Workspace& ws) {
  checkWorkspace(model, ws, "baseInertiaRows");
  ws.Hb = ws.composite[0].matrix();
  for (int j = 0; j < model.numJoints(); ++j) ws.Hbm.col(j) = ws.composite[j + 1] * Vector6d(ws.S.col(j));
}

const Eigen::MatrixXd& crba(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "crba");
  checkJointVector(model, "crba", "q", q.size());
  forwardKinematics(model, ws, q);
  compositeInertias(model, ws);
  baseInertiaRows(model, ws);
  const int n = model.numJoints();
  ws.H.topLeftCorner<6, 6>() = ws.Hb;
  ws.H.topRightCorner(6, n) = ws.Hbm;
  ws.H.bottomLeftCorner(n, 6) = ws.Hbm.transpose();
  // H_mm(i, j) = S_i . (composite_j S_j) for i an ancestor of j (or i = j); zero otherwise.
  ws.H.bottomRightCorner(n, n).setZero();
  for (int j = 0; j < n; ++j) {
    for (int body = j + 1; body > 0; body = model.body(body).parent) {
      const int i = body - 1;
      ws.H(6 + i, 6 + j) = ws.S.col(i).dot(ws.Hbm.col(j));
      ws.H(6 + j, 6 + i) = ws.H(6 + i, 6 + j);
    }
  }
  return ws.H;
}

}  // namespace rnsplan
