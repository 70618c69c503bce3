// `rnsplan replay` (issue 15, item 2): the page is the template of share/rnsplan/replay.html with
// three.js and the plan's data filled in, and nothing else (the template has no element or call
// that loads a resource); headless Chromium (Debian chromium), with every network route closed,
// renders it at two times of the docs/first-plan plan, and the moving robot is drawn in both
// screenshots and is elsewhere in the second (its pixels counted by tests/tools/robot_pixels.py).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include <tiny_gltf.h>

#include "cli_run.hpp"
#include "trajectory/csv_reader.hpp"

namespace rnsplan {
namespace {

using test::runCli;
using test::TempDir;
namespace fs = std::filesystem;

const std::string kMission = RNSPLAN_SOURCE_DIR "/docs/first-plan/arm3-reach.json";

std::string run(const std::string& command) {
  std::string out;
  if (std::FILE* p = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
    ::pclose(p);
  }
  return out;
}

// A .glb read by TinyGLTF (its error as the failure message).
::testing::AssertionResult loadGlb(const fs::path& path, tinygltf::Model& model) {
  const std::string glb = test::readFile(path);
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(glb.data()),
                                  static_cast<unsigned int>(glb.size())))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << path << ": " << error;
}

class ReplayPage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("replay");
    out_ = (dir_->path() / "plan").string();
    const auto plan = runCli("plan " + kMission + " -o " + out_ + " -q");
    ASSERT_EQ(plan.exit_code, 0) << plan.output();
    const auto replay = runCli("replay " + kMission + " " + out_);
    ASSERT_EQ(replay.exit_code, 0) << replay.output();
    EXPECT_NE(replay.out.find("replay       " + out_ + "/replay.html"), std::string::npos) << replay.out;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static std::string out_;
};
TempDir* ReplayPage::dir_ = nullptr;
std::string ReplayPage::out_;

TEST_F(ReplayPage, IsTheTemplateWithThreeJsAndThePlanDataOnly) {
  const std::string page = test::readFile(fs::path(out_) / "replay.html");
  const std::string templ = test::readFile(RNSPLAN_SOURCE_DIR "/share/rnsplan/replay.html");
  // The template loads nothing: no element with a source, no style URL, no fetching call.
  for (const char* loader : {"src=", "href=", "url(", "fetch(", "XMLHttpRequest", "import", "Worker(", "<link", "<img",
                             "<iframe", "http:", "https:"})
    EXPECT_EQ(templ.find(loader), std::string::npos) << loader;
  const std::string markers[] = {"/*RNSPLAN_THREE_JS*/", "/*RNSPLAN_ORBIT_CONTROLS_JS*/", "/*RNSPLAN_PLAN_JSON*/"};
  std::vector<std::string> pieces;
  std::size_t from = 0;
  for (const std::string& m : markers) {
    const std::size_t at = templ.find(m, from);
    ASSERT_NE(at, std::string::npos) << m;
    pieces.push_back(templ.substr(from, at - from));
    from = at + m.size();
  }
  pieces.push_back(templ.substr(from));
  const std::string three = test::readFile("/usr/share/javascript/three/three.min.js");
  const std::string orbit = test::readFile("/usr/share/javascript/three/examples/js/controls/OrbitControls.js");
  const std::string head = pieces[0] + three + pieces[1] + orbit + pieces[2];
  ASSERT_EQ(page.substr(0, head.size()), head);
  ASSERT_GE(page.size(), head.size() + pieces[3].size());
  ASSERT_EQ(page.substr(page.size() - pieces[3].size()), pieces[3]);
  const nlohmann::json data =
      nlohmann::json::parse(page.substr(head.size(), page.size() - head.size() - pieces[3].size()));
  EXPECT_EQ(data["mission"], "arm3-reach");
  EXPECT_EQ(data["t"].size(), data["poses"].size());
  EXPECT_EQ(data["t"].size(), data["attitude_error"].size());
  EXPECT_EQ(data["poses"][0].size(), 7u * data["bodies"].get<std::size_t>());
}

TEST_F(ReplayPage, HeadlessChromiumDrawsTheRobotMovingWithTheNetworkClosed) {
  const std::string url = "file://" + fs::absolute(fs::path(out_) / "replay.html").string();
  std::map<std::string, std::string> shots;
  for (const char* t : {"0.5", "5.5"}) {
    const std::string png = (dir_->path() / (std::string("t") + t + ".png")).string();
    // No sandbox (CI runs as root); software WebGL; no route to any host.
    const std::string command = "chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
                                "--hide-scrollbars --window-size=800,600 --disable-background-networking "
                                "--proxy-server=127.0.0.1:9 --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir=" +
                                (dir_->path() / "profile").string() + " --screenshot=" + png + " '" + url +
                                "?t=" + t + "' 2>&1";
    const std::string log = run(command);
    ASSERT_TRUE(fs::exists(png)) << command << "\n" << log;
    shots[t] = png;
  }
  const std::string counts = run("/usr/bin/python3 " RNSPLAN_SOURCE_DIR "/tests/tools/robot_pixels.py " + shots["0.5"] +
                                 " " + shots["5.5"]);
  int a = -1, b = -1, moved = -1;
  ASSERT_EQ(std::sscanf(counts.c_str(), "a %d\nb %d\nmoved %d", &a, &b, &moved), 3) << counts;
  // The arm (a 3-link arm of 5 cm cylinders and 10 cm boxes, ~2 m from the camera) covers
  // thousands of pixels of 800 x 600; the reach moves it by ~0.75 m at the tool.
  EXPECT_GT(a, 500) << counts;
  EXPECT_GT(b, 500) << counts;
  EXPECT_GT(moved, 300) << counts;
}

// replay.glb read back by TinyGLTF: a node per body with a translation and a rotation channel at
// the frame times, and the base node's translations are the base positions of trajectory.csv at
// those times (the CSV's prediction, against the scene's base placed from the fixed CoM).
TEST_F(ReplayPage, GltfHoldsTheAnimatedBodiesAndTheBaseFollowsTheCsv) {
  ASSERT_EQ(test::readFile(fs::path(out_) / "replay.glb").substr(0, 4), "glTF");
  tinygltf::Model model;
  ASSERT_TRUE(loadGlb(fs::path(out_) / "replay.glb", model));
  EXPECT_EQ(model.asset.version, "2.0");
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& animation = model.animations[0];
  // arm3: the base, three wheel rotors, three arm links.
  const std::size_t bodies = 7;
  ASSERT_EQ(animation.channels.size(), 2 * bodies);
  std::size_t meshes = 0;
  for (const tinygltf::Node& n : model.nodes) meshes += n.mesh >= 0;
  EXPECT_GE(meshes, 4u);  // base, l1, l2, l3 (and the crate)
  const auto floats = [&](int accessor) {
    const tinygltf::Accessor& a = model.accessors[accessor];
    const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
    const float* p = reinterpret_cast<const float*>(model.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(p, p + a.count * (a.type == TINYGLTF_TYPE_SCALAR ? 1 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4));
  };
  const tinygltf::AnimationChannel& base = animation.channels[0];
  ASSERT_EQ(base.target_node, 0);
  ASSERT_EQ(base.target_path, "translation");
  const std::vector<float> t = floats(animation.samplers[base.sampler].input);
  const std::vector<float> xyz = floats(animation.samplers[base.sampler].output);
  ASSERT_EQ(xyz.size(), 3 * t.size());
  const Trajectory csv = readTrajectoryCsv(out_ + "/trajectory.csv", {"j1", "j2", "j3", "rw1", "rw2", "rw3"}).trajectory;
  std::size_t matched = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    for (const TrajectorySample& s : csv.samples)
      if (std::abs(s.t - t[k]) < 1e-4) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(xyz[3 * k + i], s.p_IB(i), 1e-5) << "t = " << s.t;
        ++matched;
        break;
      }
  EXPECT_EQ(matched, t.size());
}

// An STL mesh (here an obstacle: a tetrahedron scaled by 2, far from the arm) is in the page as
// its scaled triangle soup and in the glTF as a 12-vertex mesh.
TEST(Replay, StlMeshesAreInThePageAndTheGltf) {
  TempDir dir("replay_mesh");
  fs::copy_file(RNSPLAN_SOURCE_DIR "/docs/first-plan/arm3.urdf", dir.path() / "arm3.urdf");
  const double v[4][3] = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::ostringstream stl;
  stl << "solid tetra\n";
  for (const auto& f : faces) {
    stl << "facet normal 0 0 0\nouter loop\n";
    for (int i : f) stl << "vertex " << v[i][0] << " " << v[i][1] << " " << v[i][2] << "\n";
    stl << "endloop\nendfacet\n";
  }
  stl << "endsolid tetra\n";
  dir.file("tetra.stl", stl.str());
  std::string mission = test::readFile(kMission);
  const std::string crate = R"({"name": "crate")";
  mission.replace(mission.find(crate), 0,
                  R"({"name": "tetra", "mesh": {"file": "tetra.stl", "scale": [2, 2, 2]}, "pose": {"xyz": [-3, 0, 0]}}, )");
  const std::string path = dir.file("m.json", mission);
  const std::string out = (dir.path() / "plan").string();
  ASSERT_EQ(runCli("plan " + path + " -o " + out + " -q").exit_code, 0);
  ASSERT_EQ(runCli("replay " + path + " " + out).exit_code, 0);
  const std::string page = test::readFile(fs::path(out) / "replay.html");
  const std::string open = "<script id=\"plan\" type=\"application/json\">";
  const std::size_t at = page.find(open) + open.size();
  const nlohmann::json data = nlohmann::json::parse(page.substr(at, page.find("</script>", at) - at));
  std::size_t meshes = 0;
  for (const nlohmann::json& shape : data["shapes"]) {
    if (shape["kind"] != "mesh") continue;
    ++meshes;
    EXPECT_EQ(shape["body"], -1);
    EXPECT_EQ(shape["xyz"], nlohmann::json({-3, 0, 0}));
    ASSERT_EQ(shape["vertices"].size(), 36u);
    for (int k = 0; k < 12; ++k)
      for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(shape["vertices"][3 * k + i].get<double>(), 2 * v[faces[k / 3][k % 3]][i]);
  }
  EXPECT_EQ(meshes, 1u);
  tinygltf::Model model;
  ASSERT_TRUE(loadGlb(fs::path(out) / "replay.glb", model));
  std::size_t twelve = 0;
  for (const tinygltf::Mesh& mesh : model.meshes) twelve += model.accessors[mesh.primitives[0].attributes.at("POSITION")].count == 12;
  EXPECT_EQ(twelve, 1u);
}

}  // namespace
}  // namespace rnsplan
