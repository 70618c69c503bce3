// STL parsing: binary (80-byte header, uint32 count, 50 bytes per triangle, little-endian
// float32) and ASCII ("facet normal ... outer loop vertex x y z ... endloop endfacet").
#include "collision/stl_mesh.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "model/errors.hpp"
#include "model/input_file.hpp"
#include "model/limits.hpp"

namespace rnsplan {
namespace {

constexpr std::size_t kBinaryHeader = 84;
constexpr std::size_t kBinaryTriangle = 50;
// Largest |coordinate| of a vertex, in the file's units: 1000 km in m, 1 km in mm (the mesh scale
// is bounded separately, limits::kMeshScale); float32 STL values reach 3e38.
constexpr double kMaxCoordinate = 1e6;
// A triangle counts as having area above this fraction of the squared bounding-box diagonal
// (1e-12: a double cross product of coordinates of that box is exact to ~1e-16 of it).
constexpr double kDegenerateArea = 1e-12;

std::uint32_t readU32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

float readF32(const char* p) {
  const std::uint32_t bits = readU32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

TriangleMesh parseBinary(const std::string& data, std::size_t count) {
  TriangleMesh mesh;
  mesh.vertices.reserve(3 * count);
  for (std::size_t t = 0; t < count; ++t) {
    const char* facet = data.data() + kBinaryHeader + t * kBinaryTriangle + 12;  // skip normal
    for (int v = 0; v < 3; ++v)
      mesh.vertices.emplace_back(readF32(facet + 12 * v), readF32(facet + 12 * v + 4),
                                 readF32(facet + 12 * v + 8));
  }
  return mesh;
}

TriangleMesh parseAscii(const std::string& data, const std::string& path) {
  TriangleMesh mesh;
  std::istringstream in(data);
  std::string token;
  while (in >> token) {
    if (token != "vertex") continue;
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z()))
      throw InputError(path, "", "ASCII STL: \"vertex\" must be followed by three numbers");
    mesh.vertices.push_back(v);
  }
  if (mesh.vertices.size() % 3 != 0)
    throw InputError(path, "", "ASCII STL: " + std::to_string(mesh.vertices.size()) +
                                   " vertices is not three per facet");
  return mesh;
}

}  // namespace

TriangleMesh readStl(const std::string& path) {
  const std::string data = readInputFile(path, "mesh file");

  TriangleMesh mesh;
  // Some binary files also begin with "solid", so the size test comes first.
  if (data.size() >= kBinaryHeader &&
      data.size() == kBinaryHeader + kBinaryTriangle * std::size_t(readU32(data.data() + 80)))
    mesh = parseBinary(data, readU32(data.data() + 80));
  else if (data.compare(0, 5, "solid") == 0)
    mesh = parseAscii(data, path);
  else
    throw InputError(path, "", "not an STL file (neither binary STL of consistent size nor ASCII "
                               "STL starting with \"solid\")");

  if (mesh.vertices.empty()) throw InputError(path, "", "the STL file has no triangles");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(path, "", "the STL file has a vertex that is not a finite number");
    if (v.cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InputError(path, "", "the STL file has a vertex coordinate of " + shortNumber(v.cwiseAbs().maxCoeff()) +
                                     "; at most " + shortNumber(kMaxCoordinate) + " (in the file's units) is allowed");
  }
  // FCL's GJK (libccd) aborts the process on a mesh without extent; one triangle with area is
  // enough (flat plates and stray slivers are fine).
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  const double area_floor = kDegenerateArea * box.sizes().squaredNorm();
  bool has_area = false;
  for (std::size_t t = 0; t + 2 < mesh.vertices.size() && !has_area; t += 3) {
    const Eigen::Vector3d& a = mesh.vertices[t];
    has_area = 0.5 * (mesh.vertices[t + 1] - a).cross(mesh.vertices[t + 2] - a).norm() > area_floor;
  }
  if (!has_area)
    throw InputError(path, "", "every triangle of the STL file has zero area (all its vertices on a line or a "
                               "point): a degenerate mesh, which collision checking cannot use");
  return mesh;
}

}  // namespace rnsplan
