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

// "line L, column C" of the 1-based byte offset `byte` in text (0: the start), for messages.
std::string lineColumn(const std::string& text, std::size_t byte);

// Elements nested deeper than this are refused before an XML parser sees them: TinyXML parses
// recursively, and some 100 000 levels overflow its stack. A URDF needs 5, an SRDF 3.
inline constexpr int kMaxXmlDepth = 64;

// Throws InputError(source, "line L, column C", ...) when an element of the XML text opens more
// than kMaxXmlDepth levels deep. Counts start and end tags (skipping comments, CDATA,
// declarations and quoted attribute values); what is malformed otherwise is the parser's to report.
void checkXmlNesting(const std::string& xml, const std::string& source);

}  // namespace rnsplan
