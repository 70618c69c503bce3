// Reading one input file whole (mission, URDF, mesh, trajectory CSV, trajectory.json), for every
// layer. Only a regular file of at most kMaxInputFileBytes is read: a device (/dev/zero,
// /dev/urandom), a FIFO or a folder is refused before a byte is read, so a wrong path can neither
// hang rnsplan nor exhaust its memory.
#pragma once

#include <cstdint>
#include <string>

namespace rnsplan {

// 64 MiB: ten times the largest input rnsplan ships (a mesh of ~1 M triangles is 50 MB as
// binary STL); far below the memory of any machine that plans.
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

// The contents of `path`. `what` names the file in messages ("mission file", "URDF file").
// Throws InputError "path: ..." when it does not exist, is a folder, is not a regular file or is
// larger than kMaxInputFileBytes; EnvironmentError when the system refuses to read it
// (permission denied, an I/O error).
std::string readInputFile(const std::string& path, const std::string& what);

}  // namespace rnsplan
