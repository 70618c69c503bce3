// `rnsplan collisions ROBOT.urdf [-o ROBOT.srdf] [--samples N] ...`: the self pairs that need no
// collision check (adjacent, always or never in collision over sampled configurations;
// collision/collision_setup.hpp), written as an SRDF (model/srdf.hpp) that `check` and `plan`
// read when it lies beside the URDF or the mission names it (robot.srdf).
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "collision/collision_setup.hpp"
#include "model/srdf.hpp"
#include "model/urdf_loader.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

struct CollisionsOptions {
  std::string urdf;
  std::string output;
  CollisionSetupOptions setup;
};

int runCollisions(const CollisionsOptions& opt) {
  const RobotModel model = loadUrdfFile(opt.urdf);
  std::optional<OutputFile> file;
  if (!opt.output.empty()) file.emplace(opt.output);  // a folder that cannot be written fails before sampling
  const CollisionSetup setup = computeCollisionSetup(model, opt.setup);
  Srdf srdf{model.name(), setup.disabled()};
  char comment[256];
  std::snprintf(comment, sizeof comment,
                "rnsplan collisions: %d configurations sampled within the joint limits (seed %u); Always: in contact "
                "in >= %g of them, Never: never closer than %g m",
                setup.samples, opt.setup.seed, opt.setup.always_fraction, opt.setup.never_margin_m);
  const std::string text = srdfText(srdf, comment);
  if (!file) {
    std::fputs(text.c_str(), stdout);
    return kExitOk;
  }
  file->commit(text);
  int counts[3] = {0, 0, 0}, checked = 0;
  std::printf("%-24s %-24s %-9s %s\n", "link1", "link2", "reason", "in contact");
  for (const LinkPairVerdict& v : setup.pairs) {
    const char* reason = v.reason.empty() ? "checked" : v.reason.c_str();
    if (v.reason == "Adjacent") ++counts[0];
    else if (v.reason == "Always") ++counts[1];
    else if (v.reason == "Never") ++counts[2];
    else ++checked;
    if (v.reason == "Adjacent")
      std::printf("%-24s %-24s %-9s\n", v.link1.c_str(), v.link2.c_str(), reason);
    else
      std::printf("%-24s %-24s %-9s %.3f\n", v.link1.c_str(), v.link2.c_str(), reason,
                  static_cast<double>(v.colliding) / setup.samples);
  }
  std::printf("%zu link pairs: %d Adjacent, %d Always, %d Never disabled; %d stay checked; wrote %s\n",
              setup.pairs.size(), counts[0], counts[1], counts[2], checked, opt.output.c_str());
  return kExitOk;
}

}  // namespace

void setupCollisions(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CollisionsOptions>();
  CLI::App* sub = app.add_subcommand(
      "collisions",
      "Find the pairs of robot links that need no collision check, as MoveIt's Setup Assistant\n"
      "does, and write them as <disable_collisions> entries of an SRDF. Each pair of links with\n"
      "collision shapes is Adjacent (same body, parent and child, or neighbours across a link\n"
      "without shapes), Always (in contact in at least --always-fraction of the configurations\n"
      "sampled within the joint limits: e.g. overlapping spheres of neighbouring links), Never\n"
      "(never closer than --never-margin in any sample), or stays checked. `check` and `plan` read\n"
      "the SRDF beside the URDF (ROBOT.srdf next to ROBOT.urdf) or the one a mission names in\n"
      "robot.srdf. Without -o the SRDF goes to stdout; with -o, a table of every pair.\n"
      "Exit: 0 written; 2 invalid input; 4 the output cannot be written.");
  sub->add_option("urdf", opt->urdf, "robot URDF file")->required();
  sub->add_option("-o,--output", opt->output, "SRDF file to write (e.g. ROBOT.srdf beside ROBOT.urdf)");
  sub->add_option("--samples", opt->setup.samples, "configurations sampled (default 10000)")
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--always-fraction", opt->setup.always_fraction,
                  "share of the samples in contact for Always (default 0.95)")
      ->check(finiteIn(1e-6, 1.0));
  sub->add_option("--never-margin", opt->setup.never_margin_m,
                  "closest approach in m below which a pair is not Never (default 0.05)")
      ->check(finiteIn(0.0, 10.0));
  sub->add_option("--seed", opt->setup.seed, "random seed of the samples (same seed, same file)");
  sub->callback([opt, &exit_code] { exit_code = runCollisions(*opt); });
}

}  // namespace rnsplan::cli
