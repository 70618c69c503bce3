// libFuzzer harness for the URDF loader (scripts/fuzz runs it): the input bytes are URDF text
// for rnsplan::loadUrdfString (urdfdom's parser, then rnsplan's validation and model building),
// lenient and then strict. A robot that loads is then run through forward kinematics, the
// angular coupling matrix and the RNS basis at q = 0, the first things `rnsplan inspect` and
// the planner compute. The expected failure is rnsplan::InputError; any other exception aborts
// (a bug, reported as a crash), and so does anything ASan or UBSan catches.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <Eigen/Core>

#include "dynamics/kinematics.hpp"
#include "dynamics/rns.hpp"
#include "dynamics/workspace.hpp"
#include "model/errors.hpp"
#include "model/robot_model.hpp"
#include "model/urdf_loader.hpp"

// urdfdom 3.0 links its parsed tree by shared_ptr child lists, so a kinematic loop is a reference
// cycle. The loader frees every model urdfdom returns (it empties those lists), but when the loop
// comes with a second root link urdfdom itself gives up and drops the model without breaking the
// cycle: a leak inside liburdfdom_model that rnsplan never gets hold of. LeakSanitizer reads this
// hook at start-up.
extern "C" const char* __lsan_default_suppressions() { return "leak:liburdfdom_model.so\n"; }

namespace {

[[noreturn]] void bug(const char* step, const char* what) {
  std::fprintf(stderr, "fuzz_urdf: %s threw an unexpected exception: %s\n", step, what);
  std::abort();
}

// Larger trees say nothing new and only slow the fuzzer down.
constexpr int kMaxJointsForDynamics = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  // Relative mesh paths resolve here (the loader only resolves them; it does not read meshes).
  const std::string base_dir = std::string(RNSPLAN_SOURCE_DIR) + "/robots/servicer7";
  for (const bool strict : {false, true}) {
    rnsplan::UrdfLoadOptions options;
    options.strict = strict;
    try {
      const rnsplan::RobotModel model = rnsplan::loadUrdfString(xml, "<fuzz>", options, base_dir);
      if (model.numJoints() > kMaxJointsForDynamics) return 0;
      try {
        rnsplan::Workspace ws(model);
        const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.numJoints());
        rnsplan::forwardKinematics(model, ws, q);
        rnsplan::angularCoupling(model, ws, q);
        rnsplan::rnsBasis(model, ws, q);
      } catch (const std::exception& e) {
        bug("dynamics on a loaded robot", e.what());
      }
    } catch (const rnsplan::InputError&) {
      return 0;  // rejected by the lenient load: the strict one rejects it too
    } catch (const std::exception& e) {
      bug(strict ? "loadUrdfString (strict)" : "loadUrdfString", e.what());
    }
  }
  return 0;
}
