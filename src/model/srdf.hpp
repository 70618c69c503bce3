// The collision part of an SRDF (MoveIt's Semantic Robot Description Format, the file that sits
// beside a URDF): which pairs of links are not checked against each other, and why. rnsplan
// reads <disable_collisions link1 link2 reason> and <enable_collisions link1 link2> (an enable
// entry takes a pair out again) and ignores the other SRDF elements (groups, end effectors,
// virtual joints), which say nothing about collisions. `rnsplan collisions` writes the file.
// urdfdom does not read SRDF; TinyXML, its XML parser, does (line numbers in messages).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.hpp"

namespace rnsplan {

struct DisabledCollision {
  std::string link1, link2;
  std::string reason;  // MoveIt's words: "Adjacent", "Always", "Never", "Default", "User"; may be empty
};

struct Srdf {
  std::string robot_name;  // <robot name="...">: the URDF's robot
  std::vector<DisabledCollision> disabled;  // enable_collisions already applied, no repeated pair
};

// Parses SRDF text; source names it in messages. Throws InputError(source, "line L", what) for
// malformed XML, a root other than <robot>, a disable/enable entry without link1 or link2.
Srdf parseSrdf(const std::string& xml, const std::string& source);
// readInputFile + parseSrdf.
Srdf readSrdf(const std::string& path);

// Checks the SRDF against the robot it is used with: the same robot name and links that exist.
// InputError naming source, the entry and the valid links otherwise.
void checkSrdfAgainstRobot(const Srdf& srdf, const RobotModel& model, const std::string& source);

// The SRDF text of `srdf` (XML declaration, <robot name>, one <disable_collisions> a line, in
// the given order), with `comment` (may be empty) as an XML comment after the declaration.
std::string srdfText(const Srdf& srdf, const std::string& comment);

// The SRDF found beside a URDF: the same path with the extension .srdf (robots/x/x.urdf ->
// robots/x/x.srdf) when that is a regular file, else nullopt.
std::optional<std::string> srdfBesideUrdf(const std::string& urdf_path);
std::string srdfPathForUrdf(const std::string& urdf_path);  // that path, whether or not it exists

}  // namespace rnsplan
