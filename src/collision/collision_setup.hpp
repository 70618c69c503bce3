// Which self pairs of a robot need no collision check, found by sampling configurations, as
// MoveIt's Setup Assistant does for its SRDF (`rnsplan collisions`). Each pair of links with
// collision shapes is one of:
// - "Adjacent": on the same body (merged by a fixed joint), parent and child, or neighbours
//   across a body without shapes: they touch at their joint by design (CollisionWorld never
//   checks the first two; the third it checks unless disabled);
// - "Always": in contact (FCL, no padding) in at least always_fraction of the samples: spheres
//   that approximate neighbouring links overlap whatever the joints do;
// - "Never": never closer than never_margin_m in any sample: checking them costs time only;
// - checked: the rest, which stay in the collision checks.
// Samples are drawn uniformly within the joint limits (continuous joints: one turn), the base
// fixed (self pairs do not depend on the base pose). A heuristic, as in MoveIt: a "Never" pair
// may still meet in a configuration no sample hit, hence the margin.
#pragma once

#include <cstdint>
#include <vector>

#include "model/robot_model.hpp"
#include "model/srdf.hpp"

namespace rnsplan {

struct CollisionSetupOptions {
  int samples = 10000;              // configurations drawn, >= 1
  double always_fraction = 0.95;    // in (0, 1]: share of samples in contact for "Always"
  double never_margin_m = 0.05;     // >= 0: closest approach below which a pair is not "Never"
  std::uint32_t seed = 1;           // same seed, same result
};

struct LinkPairVerdict {
  std::string link1, link2;  // in model frame order
  std::string reason;        // "Adjacent", "Always", "Never", or empty: stays checked
  int colliding = 0;         // samples in contact
  int near = 0;              // samples closer than never_margin_m
};

struct CollisionSetup {
  int samples = 0;
  std::vector<LinkPairVerdict> pairs;  // every pair of links with collision shapes

  // The pairs with a reason, Adjacent first, then Always, then Never, as SRDF entries.
  std::vector<DisabledCollision> disabled() const;
};

// Classifies every pair of links with collision shapes. std::invalid_argument for options
// outside their ranges.
CollisionSetup computeCollisionSetup(const RobotModel& model, const CollisionSetupOptions& options);

}  // namespace rnsplan
