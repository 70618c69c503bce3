// Google Benchmark of the dynamics hot paths, one set per robot found in robots/<name>/<name>.urdf:
// BM_MassMatrix (crba), BM_AngularCoupling (Hbar from q), BM_RnsProjector (Hbar and P from q),
// BM_Gjm (generalized Jacobian of the end-effector frame), BM_Rnea, BM_PropagationStep (one RK4
// step of the planners' reactionless field) and BM_ForwardDynamics. Configurations are random within the
// joint limits (fixed seed) and cycled, so data-dependent work (the SVD's sweeps) is averaged.
// Target: BM_RnsProjector/servicer7 (10 moving joints) under 1 us.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "dynamics/crba.hpp"
#include "dynamics/free_floating.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/rnea.hpp"
#include "dynamics/rns.hpp"
#include "model/urdf_loader.hpp"
#include "planners/rns_steering.hpp"

namespace {

using rnsplan::RobotModel;
using rnsplan::Workspace;

constexpr int kConfigurations = 16;

struct Case {
  std::shared_ptr<const RobotModel> model;
  std::vector<Eigen::VectorXd> q, dq, tau;
  std::vector<rnsplan::Vector6d> nu0;
  int frame = 0;
};

// "arm_ee" if there, else the first "*_ee" frame, else the last frame.
int endEffectorFrame(const RobotModel& m) {
  if (const auto f = m.findFrame("arm_ee")) return *f;
  for (std::size_t f = 0; f < m.frames().size(); ++f) {
    const std::string& name = m.frames()[f].name;
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ee") == 0) return static_cast<int>(f);
  }
  return static_cast<int>(m.frames().size()) - 1;
}

Case makeCase(std::shared_ptr<const RobotModel> model) {
  Case c;
  c.model = std::move(model);
  c.frame = endEffectorFrame(*c.model);
  const int n = c.model->numJoints();
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  for (int k = 0; k < kConfigurations; ++k) {
    Eigen::VectorXd q(n), dq(n), tau(n);
    for (int j = 0; j < n; ++j) {
      const rnsplan::Body& b = c.model->jointBody(j);
      const double lo = std::isfinite(b.lower) ? b.lower : -EIGEN_PI, hi = std::isfinite(b.upper) ? b.upper : EIGEN_PI;
      q(j) = std::uniform_real_distribution<double>(lo, hi)(rng);
      dq(j) = 0.1 * normal(rng);
      tau(j) = normal(rng);
    }
    rnsplan::Vector6d nu0;
    for (int i = 0; i < 6; ++i) nu0(i) = 0.01 * normal(rng);
    c.q.push_back(q);
    c.dq.push_back(dq);
    c.tau.push_back(tau);
    c.nu0.push_back(nu0);
  }
  return c;
}

// Times fn(workspace, k) for configuration k = 0, 1, ... cycling; fn returns a pointer to its
// result, which the compiler must then assume is read.
template <class F>
void cycle(benchmark::State& state, const Case& c, F fn) {
  Workspace ws(*c.model);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fn(ws, k));
    benchmark::ClobberMemory();
    k = (k + 1) % kConfigurations;
  }
  state.SetLabel(std::to_string(c.model->numJoints()) + " joints");
}

void massMatrix(benchmark::State& state, const Case& c) {
  cycle(state, c, [&](Workspace& ws, int k) { return rnsplan::crba(*c.model, ws, c.q[k]).data(); });
}

void angularCoupling(benchmark::State& state, const Case& c) {
  cycle(state, c, [&](Workspace& ws, int k) { return rnsplan::angularCoupling(*c.model, ws, c.q[k]).data(); });
}

void rnsProjector(benchmark::State& state, const Case& c) {
  cycle(state, c, [&](Workspace& ws, int k) { return rnsplan::rnsProjector(*c.model, ws, c.q[k]).data(); });
}

void gjm(benchmark::State& state, const Case& c) {
  cycle(state, c, [&](Workspace& ws, int k) { return rnsplan::generalizedJacobian(*c.model, ws, c.q[k], c.frame).data(); });
  state.SetLabel(std::to_string(c.model->numJoints()) + " joints, frame " + c.model->frames()[c.frame].name);
}

void rnea(benchmark::State& state, const Case& c) {
  const rnsplan::Vector6d dnu0 = rnsplan::Vector6d::Constant(0.01);
  const Eigen::VectorXd ddq = Eigen::VectorXd::Constant(c.model->numJoints(), 0.1);
  cycle(state, c, [&](Workspace& ws, int k) {
    return rnsplan::rnea(*c.model, ws, c.q[k], c.nu0[k], c.dq[k], dnu0, ddq).data();
  });
}

void forwardDynamics(benchmark::State& state, const Case& c) {
  std::vector<rnsplan::FreeFloatingState> states(kConfigurations);
  for (int k = 0; k < kConfigurations; ++k) {
    states[k].q = c.q[k];
    states[k].dq = c.dq[k];
    states[k].nu0 = c.nu0[k];
  }
  cycle(state, c, [&](Workspace& ws, int k) { return rnsplan::forwardDynamics(*c.model, ws, states[k], c.tau[k]).data(); });
}

// One RK4 step of the planners' reactionless field (RnsSteering::integrate on a one-step grid,
// every joint driven, a constant control): four evaluations of RnsSystem::drivenField.
void propagationStep(benchmark::State& state, const Case& c) {
  const int n = c.model->numJoints();
  rnsplan::JointSplit split;
  for (int j = 0; j < n; ++j) split.driven.push_back(j);
  const rnsplan::RnsSystem sys(*c.model, split, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Constant(n, -1e3),
                               Eigen::VectorXd::Constant(n, 1e3));
  rnsplan::RnsScratch scratch(*c.model);
  const rnsplan::RnsSteering steering(sys, rnsplan::SteeringOptions{});
  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(n, 2 * steering.options().harmonics + 1);
  Eigen::VectorXd end;
  int k = 0;
  for (auto _ : state) {
    lambda.col(0) = c.dq[k];
    end = steering.integrate(scratch, c.q[k], lambda, 1, nullptr, nullptr);
    benchmark::DoNotOptimize(end.data());
    k = (k + 1) % kConfigurations;
  }
  state.SetLabel(std::to_string(n) + " joints");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  const std::filesystem::path robots = std::filesystem::path(RNSPLAN_SOURCE_DIR) / "robots";
  std::vector<std::string> names;
  if (std::filesystem::is_directory(robots))
    for (const auto& entry : std::filesystem::directory_iterator(robots))
      if (std::filesystem::exists(entry.path() / (entry.path().filename().string() + ".urdf")))
        names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) std::cerr << "rnsplan_bench: no robots/<name>/<name>.urdf under " << robots << "\n";

  std::vector<std::shared_ptr<Case>> cases;
  for (const std::string& name : names) {
    try {
      const std::string file = (robots / name / (name + ".urdf")).string();
      cases.push_back(std::make_shared<Case>(makeCase(std::make_shared<RobotModel>(rnsplan::loadUrdfFile(file)))));
    } catch (const std::exception& e) {
      std::cerr << "rnsplan_bench: skipping " << name << ": " << e.what() << "\n";
      continue;
    }
    const std::shared_ptr<Case> c = cases.back();
    benchmark::RegisterBenchmark(("BM_MassMatrix/" + name).c_str(), [c](benchmark::State& s) { massMatrix(s, *c); });
    benchmark::RegisterBenchmark(("BM_AngularCoupling/" + name).c_str(), [c](benchmark::State& s) { angularCoupling(s, *c); });
    benchmark::RegisterBenchmark(("BM_RnsProjector/" + name).c_str(), [c](benchmark::State& s) { rnsProjector(s, *c); });
    benchmark::RegisterBenchmark(("BM_Gjm/" + name).c_str(), [c](benchmark::State& s) { gjm(s, *c); });
    benchmark::RegisterBenchmark(("BM_Rnea/" + name).c_str(), [c](benchmark::State& s) { rnea(s, *c); });
    benchmark::RegisterBenchmark(("BM_PropagationStep/" + name).c_str(),
                                 [c](benchmark::State& s) { propagationStep(s, *c); });
    benchmark::RegisterBenchmark(("BM_ForwardDynamics/" + name).c_str(),
                                 [c](benchmark::State& s) { forwardDynamics(s, *c); });
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
