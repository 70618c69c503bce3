// Sampling the self pairs of a robot into Adjacent / Always / Never (collision_setup.hpp).
#include "collision/collision_setup.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "collision/collision_query.hpp"

namespace rnsplan {
namespace {

// The link pairs (frame indices, a < b) found closer than the world's padding at q.
std::set<std::pair<int, int>> touchingLinks(const CollisionWorld& world, CollisionWorkspace& ws,
                                            const Eigen::VectorXd& q) {
  CollisionRequest request;
  request.environment = false;
  request.max_pairs = std::numeric_limits<std::size_t>::max();
  CollisionResult result;
  std::set<std::pair<int, int>> links;
  inCollision(world, ws, Eigen::Isometry3d::Identity(), q, request, result);
  for (const CollisionPair& p : result.pairs) {
    const int a = *world.model().findFrame(p.link), b = *world.model().findFrame(p.other);
    links.insert({std::min(a, b), std::max(a, b)});
  }
  return links;
}

}  // namespace

std::vector<DisabledCollision> CollisionSetup::disabled() const {
  std::vector<DisabledCollision> out;
  for (const char* reason : {"Adjacent", "Always", "Never"})
    for (const LinkPairVerdict& v : pairs)
      if (v.reason == reason) out.push_back({v.link1, v.link2, v.reason});
  return out;
}

CollisionSetup computeCollisionSetup(const RobotModel& model, const CollisionSetupOptions& options) {
  if (options.samples < 1 || !(options.always_fraction > 0.0 && options.always_fraction <= 1.0) ||
      !(options.never_margin_m >= 0.0))
    throw std::invalid_argument("computeCollisionSetup: samples >= 1, always_fraction in (0, 1], never_margin_m >= 0");
  // Links with collision shapes, by frame index.
  std::set<int> shaped;
  for (const Body& body : model.bodies())
    for (const CollisionShape& shape : body.shapes) shaped.insert(*model.findFrame(shape.link));

  CollisionSetup setup;
  setup.samples = options.samples;
  std::map<std::pair<int, int>, std::size_t> candidates;  // frame pair -> index in setup.pairs
  for (auto a = shaped.begin(); a != shaped.end(); ++a)
    for (auto b = std::next(a); b != shaped.end(); ++b) {
      const Frame &fa = model.frames()[*a], &fb = model.frames()[*b];
      LinkPairVerdict v{fa.name, fb.name, "", 0, 0};
      const bool adjacent = fa.body == fb.body || model.body(fa.body).parent == fb.body ||
                            model.body(fb.body).parent == fa.body ||
                            neighboursAcrossShapelessBody(model, fa.body, fb.body);
      if (adjacent)
        v.reason = "Adjacent";
      else
        candidates[{*a, *b}] = setup.pairs.size();
      setup.pairs.push_back(std::move(v));
    }

  CollisionWorld contact(model, {}, CollisionWorldOptions{});
  CollisionWorldOptions margin_options;
  margin_options.padding_m = options.never_margin_m;
  CollisionWorld margin(model, {}, margin_options);
  CollisionWorkspace contact_ws(contact), margin_ws(margin);
  std::mt19937 random(options.seed);
  Eigen::VectorXd q;
  for (int k = 0; k < options.samples; ++k) {
    sampleConfiguration(model, random, q);
    for (const auto& pair : touchingLinks(contact, contact_ws, q))
      if (const auto it = candidates.find(pair); it != candidates.end()) ++setup.pairs[it->second].colliding;
    for (const auto& pair : touchingLinks(margin, margin_ws, q))
      if (const auto it = candidates.find(pair); it != candidates.end()) ++setup.pairs[it->second].near;
  }
  for (const auto& [frames, index] : candidates) {
    LinkPairVerdict& v = setup.pairs[index];
    if (v.colliding >= options.always_fraction * options.samples)
      v.reason = "Always";
    else if (v.near == 0)
      v.reason = "Never";
  }
  return setup;
}

}  // namespace rnsplan
