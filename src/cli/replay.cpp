// `rnsplan replay MISSION.json [DIR]`: DIR/replay.html, a self-contained page that replays a plan
// in 3-D: the robot's collision shapes (boxes, spheres, cylinders, STL meshes) on their bodies,
// the obstacles, the base moving as the samples have it, play/pause, a time slider and the base
// attitude error at the current time. three.js and its OrbitControls (Debian libjs-three,
// RNSPLAN_THREE_DIR) and the plan's data are written into the page (share/rnsplan/replay.html),
// so it opens offline from a file:// URL and loads nothing.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/plan_folder.hpp"
#include "collision/collision_query.hpp"
#include "collision/stl_mesh.hpp"
#include "dynamics/kinematics.hpp"
#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "trajectory/output_folder.hpp"

namespace rnsplan::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Frames in the page: smooth at the player's interpolation, a page of a few MB at most.
constexpr std::size_t kReplayFrames = 600;
constexpr const char* kBaseColour = "#8da2bb";   // base and the wheels inside it
constexpr const char* kArmColour = "#ff8c1a";    // every other body: what moves
constexpr const char* kObstacleColour = "#b4b4b4";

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

void putPose(json& shape, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  shape["xyz"] = {short6(X.translation().x()), short6(X.translation().y()), short6(X.translation().z())};
  shape["wxyz"] = {short6(q.w()), short6(q.x()), short6(q.y()), short6(q.z())};
}

json shapeJson(CollisionShape::Kind kind, const Eigen::Vector3d& box, double radius, double length,
               const std::string& mesh_path, const Eigen::Vector3d& scale) {
  json s;
  switch (kind) {
    case CollisionShape::Kind::Box:
      s = {{"kind", "box"}, {"size", {box.x(), box.y(), box.z()}}};
      break;
    case CollisionShape::Kind::Sphere:
      s = {{"kind", "sphere"}, {"radius", radius}};
      break;
    case CollisionShape::Kind::Cylinder:
      s = {{"kind", "cylinder"}, {"radius", radius}, {"length", length}};
      break;
    case CollisionShape::Kind::Mesh: {
      json v = json::array();
      for (const Eigen::Vector3d& p : readStl(mesh_path).vertices)
        for (int i = 0; i < 3; ++i) v.push_back(short6(p(i) * scale(i)));
      s = {{"kind", "mesh"}, {"vertices", v}};
      break;
    }
  }
  return s;
}

json replayData(const PlanFolder& plan) {
  const RobotModel& model = *plan.scene.model;
  const Trajectory& tr = plan.file.trajectory;
  json data;
  data["mission"] = plan.mission.name;
  data["tolerance"] = plan.mission.reaction.attitude_tolerance_rad;
  data["bodies"] = model.numBodies();
  json shapes = json::array();
  for (int b = 0; b < model.numBodies(); ++b) {
    const bool wheel = b > 0 && std::find(plan.scene.wheels.begin(), plan.scene.wheels.end(), b - 1) != plan.scene.wheels.end();
    for (const CollisionShape& c : model.body(b).shapes) {
      json s = shapeJson(c.kind, c.box_size, c.radius, c.length, c.mesh_path, c.mesh_scale);
      s["body"] = b;
      s["color"] = b == 0 || wheel ? kBaseColour : kArmColour;
      putPose(s, c.X_BG);
      shapes.push_back(std::move(s));
    }
  }
  for (const Obstacle& o : plan.scene.world->obstacles()) {
    json s = shapeJson(o.kind, o.box_size, o.radius, o.length, o.mesh_path, o.mesh_scale);
    s["body"] = -1;
    s["color"] = kObstacleColour;
    putPose(s, o.X_IO);
    shapes.push_back(std::move(s));
  }
  data["shapes"] = shapes;
  json t = json::array(), attitude = json::array(), poses = json::array();
  Workspace ws(model);
  for (std::size_t i : drawnSamples(tr.samples.size(), kReplayFrames)) {
    const TrajectorySample& sample = tr.samples[i];
    const Eigen::Isometry3d X_IB =
        freeFloatingBasePose(model, ws, FreeFloatingBase{sample.q_IB.toRotationMatrix(), plan.scene.r_IG}, sample.q);
    json frame = json::array();
    for (int b = 0; b < model.numBodies(); ++b) {
      const Eigen::Isometry3d X = X_IB * bodyPoseInBase(ws, b);
      const Eigen::Quaterniond q(X.linear());
      for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()})
        frame.push_back(short6(v));
    }
    t.push_back(sample.t);
    attitude.push_back(attitudeError(plan, sample));
    poses.push_back(std::move(frame));
  }
  data["t"] = t;
  data["attitude_error"] = attitude;
  data["poses"] = poses;
  data["tasks"] = json::array();
  for (const TaskSpan& span : tr.tasks) data["tasks"].push_back({{"name", span.name}, {"start", span.start}, {"end", span.end}});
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
  OutputFolder out(plan.dir, {"replay.html"}, {opt.mission});
  std::string plan_json = replayData(plan).dump();
  // Inside <script>, "</" would end the element: JSON allows "<\/" for it.
  for (std::size_t at = 0; (at = plan_json.find("</", at)) != std::string::npos; at += 3) plan_json.replace(at, 2, "<\\/");
  fill(page, "/*RNSPLAN_THREE_JS*/", three, template_path);
  fill(page, "/*RNSPLAN_ORBIT_CONTROLS_JS*/", orbit, template_path);
  fill(page, "/*RNSPLAN_PLAN_JSON*/", plan_json, template_path);
  out.write("replay.html", page);
  out.commit();
  const std::string path = (fs::path(plan.dir) / "replay.html").string();
  std::printf("replay       %s (%.1f MB; open it in a browser, offline: %s)\n", path.c_str(), page.size() / 1048576.0,
              ("file://" + fs::absolute(path).lexically_normal().string()).c_str());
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
      "paused at that time, ?speed=X plays X times real time.\n"
      "Exit: 0 written; 2 invalid input (no plan in DIR); 4 three.js missing or DIR not writable.");
  sub->add_option("mission", opt->mission, "mission file the plan was made for (JSON, format 1)")->required();
  sub->add_option("dir", opt->dir, "the plan's output folder (default out/<mission name>/, as plan writes)");
  sub->callback([opt, &exit_code] { exit_code = runReplay(*opt); });
}

}  // namespace rnsplan::cli
