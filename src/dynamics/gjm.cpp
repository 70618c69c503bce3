// Jbm from the base rows of H; Jg from the fixed-base Jacobian plus the base reaction.
#include "dynamics/gjm.hpp"

#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"

namespace rnsplan {

const Matrix6Xd& baseTwistMap(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q) {
  checkWorkspace(model, ws, "baseTwistMap");
  checkJointVector(model, "baseTwistMap", "q", q.size());
  angularCoupling(model, ws, q);
  ws.Hb_ldlt.compute(ws.Hb);
  ws.Jbm = ws.Hb_ldlt.solve(ws.Hbm);
  ws.Jbm = -ws.Jbm;
  return ws.Jbm;
}

const Matrix6Xd& generalizedJacobian(const RobotModel& model, Workspace& ws, const Eigen::VectorXd& q,
                                     int frame) {
  checkWorkspace(model, ws, "generalizedJacobian");
  checkJointVector(model, "generalizedJacobian", "q", q.size());
  checkIndex("generalizedJacobian", "frame", frame, static_cast<Eigen::Index>(model.frames().size()), "model.frames()");
  baseTwistMap(model, ws, q);
  const Eigen::Vector3d p_F = framePoseInBase(model, ws, frame).translation();
  // Base part: v_F = v0 + w0 x p_F, w_F = w0, applied to nu0 = Jbm dq.
  ws.Jg.topRows<3>() = ws.Jbm.topRows<3>();
  ws.Jg.topRows<3>().noalias() -= skew(p_F) * ws.Jbm.bottomRows<3>();  // no temporary
  ws.Jg.bottomRows<3>() = ws.Jbm.bottomRows<3>();
  // Manipulator part: joints on the path from the base to the frame's body; a motion
  // subspace about O moves the point p_F with S_v + S_w x p_F.
  for (int body = model.frames()[frame].body; body > 0; body = model.body(body).parent) {
    const int j = body - 1;
    const Eigen::Vector3d s_v = ws.S.col(j).head<3>(), s_w = ws.S.col(j).tail<3>();
    ws.Jg.col(j).head<3>() += s_v + s_w.cross(p_F);
    ws.Jg.col(j).tail<3>() += s_w;
  }
  return ws.Jg;
}

}  // namespace rnsplan
