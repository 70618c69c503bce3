// `rnsplan replay MISSION.json [DIR]`: DIR/replay.html (and DIR/replay.glb, the same animated
// scene as glTF 2.0: replay_scene.hpp), a self-contained page that replays a plan
// in 3-D: the robot's collision shapes (boxes, spheres, cylinders, STL meshes) on their bodies,
// the obstacles, the base moving as the samples have it, play/pause, a time slider and the base
// attitude error at the current time. three.js and its OrbitControls (Debian libjs-three,
// RNSPLAN_THREE_DIR) and the plan's data are written into the page (share/rnsplan/replay.html),
// so it opens offline from a file:// URL and loads nothing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/plan_folder.hpp"
#include "cli/replay_scene.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Frames in the page: smooth at the player's interpolation, a page of a few MB at most.
constexpr std::size_t kReplayFrames = 600;

struct ReplayOptions {
  std::string mission;
  std::string dir;
};

// Six significant digits: millimetre-and-better at spacecraft scale, a third of the page size.
double short6(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return std::strtod(text, nullptr);
}

// x, y, z, qw, qx, qy, qz of a pose, appended to out.
void putPose(json& out, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()})
    out.push_back(short6(v));
}

// The page's data (the format its script documents).
json pageData(const ReplayScene& scene) {
  json data;
  data["mission"] = scene.mission;
  data["tolerance"] = scene.tolerance;
  data["bodies"] = scene.bodies;
  data["shapes"] = json::array();
  for (const ReplayShape& shape : scene.shapes) {
    json s;
    switch (shape.kind) {
      case CollisionShape::Kind::Box:
        s = {{"kind", "box"}, {"size", {shape.box_size.x(), shape.box_size.y(), shape.box_size.z()}}};
        break;
      case CollisionShape::Kind::Sphere:
        s = {{"kind", "sphere"}, {"radius", shape.radius}};
        break;
      case CollisionShape::Kind::Cylinder:
        s = {{"kind", "cylinder"}, {"radius", shape.radius}, {"length", shape.length}};
        break;
      case CollisionShape::Kind::Mesh: {
        json v = json::array();
        for (const Eigen::Vector3d& p : shape.mesh_vertices)
          for (int i = 0; i < 3; ++i) v.push_back(short6(p(i)));
        s = {{"kind", "mesh"}, {"vertices", v}};
        break;
      }
    }
    s["body"] = shape.body;
    s["color"] = hexColour(shape.colour);
    json pose = json::array();
    putPose(pose, shape.X);
    s["xyz"] = {pose[0], pose[1], pose[2]};
    s["wxyz"] = {pose[3], pose[4], pose[5], pose[6]};
    data["shapes"].push_back(std::move(s));
  }
  data["t"] = scene.t;
  data["attitude_error"] = scene.attitude_error;
  data["poses"] = json::array();
  for (const auto& frame : scene.poses) {
    json f = json::array();
    for (const Eigen::Isometry3d& X : frame) putPose(f, X);
    data["poses"].push_back(std::move(f));
  }
  data["tasks"] = json::array();
  for (const TaskSpan& span : scene.tasks) data["tasks"].push_back({{"name", span.name}, {"start", span.start}, {"end", span.end}});
  return data;
}

// text with the one occurrence of marker replaced by value.
void fill(std::string& text, const std::string& marker, const std::string& value, const std::string& source) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) throw std::runtime_error(source + ": no " + marker + " to fill");
  text.replace(at, marker.size(), value);
}

// A library file of libjs-three; EnvironmentError naming the package when it is missing.
std::string threeFile(const std::string& relative) {
  const std::string path = std::string(RNSPLAN_THREE_DIR) + "/" + relative;
  if (!fs::is_regular_file(path))
    throw EnvironmentError(path, "three.js is missing: install Debian's libjs-three (scripts/setup does)");
  return readInputFile(path, "three.js");
}

int runReplay(const ReplayOptions& opt) {
  const PlanFolder plan = readPlanFolder(opt.mission, opt.dir);
  const std::string template_path = shareFile("replay.html");
  std::string page = readInputFile(template_path, "replay page template");
  const std::string three = threeFile("three.min.js"), orbit = threeFile("examples/js/controls/OrbitControls.js");
  OutputFolder out(plan.dir, {"replay.html", "replay.glb"}, {opt.mission});
  const ReplayScene scene = replayScene(plan, kReplayFrames);
  std::string plan_json = pageData(scene).dump();
  // Inside <script>, "</" would end the element: JSON allows "<\/" for it.
  for (std::size_t at = 0; (at = plan_json.find("</", at)) != std::string::npos; at += 3) plan_json.replace(at, 2, "<\\/");
  fill(page, "/*RNSPLAN_THREE_JS*/", three, template_path);
  fill(page, "/*RNSPLAN_ORBIT_CONTROLS_JS*/", orbit, template_path);
  fill(page, "/*RNSPLAN_PLAN_JSON*/", plan_json, template_path);
  const std::string glb = sceneGlb(scene);
  out.write("replay.html", page);
  out.write("replay.glb", glb);
  out.commit();
  const std::string path = (fs::path(plan.dir) / "replay.html").string();
  std::printf("replay       %s (%.1f MB; open it in a browser, offline: %s)\n", path.c_str(), page.size() / 1048576.0,
              ("file://" + fs::absolute(path).lexically_normal().string()).c_str());
  std::printf("glTF         %s/replay.glb (%.1f MB; glTF 2.0 binary with the animation, z up: Blender, other viewers)\n",
              plan.dir.c_str(), glb.size() / 1048576.0);
  return kExitOk;
}

}  // namespace

void setupReplay(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ReplayOptions>();
  CLI::App* sub = app.add_subcommand(
      "replay",
      "Write DIR/replay.html, a 3-D replay of the plan in DIR for any browser, offline: the robot's\n"
      "collision shapes (orange: what moves; grey-blue: the base and its wheels), the obstacles\n"
      "(grey), the base moving with the samples, play/pause, a time slider and the base attitude\n"
      "error at the current time; drag to orbit, scroll to zoom. three.js (Debian libjs-three) and\n"
      "the plan's data are inside the page, which loads nothing. URL parameters: ?t=SECONDS opens\n"
      "paused at that time, ?speed=X plays X times real time. Also DIR/replay.glb: the same animated\n"
      "scene as glTF 2.0 binary for Blender and other viewers (z up, as rnsplan's frames).\n"
      "Exit: 0 written; 2 invalid input (no plan in DIR); 4 three.js missing or DIR not writable.");
  sub->add_option("mission", opt->mission, "mission file the plan was made for (JSON, format 1)")->required();
  sub->add_option("dir", opt->dir, "the plan's output folder (default out/<mission name>/, as plan writes)");
  sub->callback([opt, &exit_code] { exit_code = runReplay(*opt); });
}

}  // namespace rnsplan::cli
