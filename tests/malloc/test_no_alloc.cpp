// No heap allocation in the dynamics hot path (Pinocchio's test_crba_malloc habit): after a
// warm-up, rnsProjector, generalizedJacobian, rnea (and the steps they are built from) must not
// call malloc. A separate executable, because it replaces the C allocator for the whole process:
// malloc/calloc/realloc/aligned allocations are counted while a flag is set and forwarded to
// glibc's __libc_* entry points (operator new goes through malloc, so it is counted too).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "dynamics/crba.hpp"
#include "dynamics/gjm.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "dynamics/rns.hpp"
#include "model/urdf_loader.hpp"
#include "planners/rns_system.hpp"
#include "random_robot.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

inline void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  count();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) noexcept { __libc_free(ptr); }
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  void* p = __libc_memalign(alignment, size);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace rnsplan {
namespace {

// Allocations made by fn().
template <typename F>
long allocationsOf(F&& fn) {
  g_allocations.store(0);
  g_counting.store(true);
  fn();
  g_counting.store(false);
  return g_allocations.load();
}

TEST(NoAlloc, TheCounterSeesAllocations) {
  // Without this the zero counts below could come from a counter that never fires.
  double sink = 0.0;
  EXPECT_GE(allocationsOf([&] {
              std::vector<double> v(100, 1.0);
              sink += v[1];
            }),
            1);
  EXPECT_GE(allocationsOf([&] { sink += Eigen::VectorXd::Ones(50).eval().sum(); }), 1);
  EXPECT_EQ(sink, 51.0);
}

void expectHotPathAllocationFree(const RobotModel& model) {
  Workspace ws(model);
  const int n = model.numJoints();
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd q(n);
    for (int j = 0; j < n; ++j) q(j) = normal(rng);
    qs.push_back(q);
  }
  const Eigen::VectorXd dq = Eigen::VectorXd::Constant(n, 0.1), ddq = Eigen::VectorXd::Constant(n, 0.2);
  const Vector6d nu0 = Vector6d::Constant(0.01), dnu0 = Vector6d::Constant(0.02);
  const int frame = static_cast<int>(model.frames().size()) - 1;
  double sink = 0.0;
  const auto all = [&] {
    for (const Eigen::VectorXd& q : qs) {
      sink += rnsProjector(model, ws, q)(0, 0);
      sink += generalizedJacobian(model, ws, q, frame)(0, 0);
      sink += rnea(model, ws, q, nu0, dq, dnu0, ddq)(0);
      sink += crba(model, ws, q)(0, 0);
      sink += baseTwistMap(model, ws, q)(0, 0);
      sink += baseAngularVelocity(ws, dq)(0);
    }
  };
  all();  // warm-up: nothing lazy may remain after this
  EXPECT_EQ(allocationsOf([&] { sink += rnsProjector(model, ws, qs[1])(0, 0); }), 0) << "rnsProjector";
  EXPECT_EQ(allocationsOf([&] { sink += generalizedJacobian(model, ws, qs[2], frame)(0, 0); }), 0)
      << "generalizedJacobian";
  EXPECT_EQ(allocationsOf([&] { sink += rnea(model, ws, qs[3], nu0, dq, dnu0, ddq)(0); }), 0) << "rnea";
  EXPECT_EQ(allocationsOf(all), 0) << "the whole hot path";
  EXPECT_TRUE(std::isfinite(sink));
}

// The reactionless field of the planners' search (RnsSystem::drivenField, every joint driven).
void expectFieldAllocationFree(const RobotModel& model) {
  const int n = model.numJoints();
  JointSplit split;
  for (int j = 0; j < n; ++j) split.driven.push_back(j);
  const RnsSystem sys(model, split, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Constant(n, -3.0),
                      Eigen::VectorXd::Constant(n, 3.0));
  RnsScratch s(model);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 0.3), v = Eigen::VectorXd::Constant(n, 0.1);
  Eigen::VectorXd dq(n);
  Eigen::MatrixXd Pi(n, n);
  sys.drivenField(s, x, v, dq, &Pi);  // warm-up: sizes the scratch
  EXPECT_EQ(allocationsOf([&] { sys.drivenField(s, x, v, dq); }), 0) << "drivenField";
  EXPECT_EQ(allocationsOf([&] { sys.drivenField(s, x, v, dq, &Pi); }), 0) << "drivenField with its matrix";
  EXPECT_TRUE(dq.allFinite());
}

TEST(NoAlloc, ReactionlessFieldOnTheShippedRobots) {
  ASSERT_EQ(test::shippedRobotNames().size(), 4u);
  for (const std::string& name : test::shippedRobotNames()) {
    SCOPED_TRACE(name);
    expectFieldAllocationFree(test::loadShippedRobot(name));
  }
}

TEST(NoAlloc, HotPathOnRandomTrees) {
  // 1 and 2 joints: Hbar has fewer columns than rows, a separate branch of the projector.
  for (const int joints : {1, 2, 3, 12}) {
    SCOPED_TRACE(joints);
    test::RandomRobotSpec spec;
    spec.moving_joints = joints;
    expectHotPathAllocationFree(loadUrdfString(test::randomRobot(5, spec).urdf, "random.urdf"));
  }
}

TEST(NoAlloc, HotPathOnTheShippedRobots) {
  ASSERT_EQ(test::shippedRobotNames().size(), 4u);
  for (const std::string& name : test::shippedRobotNames()) {
    SCOPED_TRACE(name);
    expectHotPathAllocationFree(test::loadShippedRobot(name));
  }
}

}  // namespace
}  // namespace rnsplan
