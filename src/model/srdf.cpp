// SRDF collision entries: reading with TinyXML, checking against the robot, writing (srdf.hpp).
#include "model/srdf.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <filesystem>

#include "model/errors.hpp"
#include "model/input_file.hpp"

namespace rnsplan {
namespace {

std::string lineOf(const TiXmlNode* node) { return "line " + std::to_string(node->Row()); }

bool samePair(const DisabledCollision& d, const std::string& a, const std::string& b) {
  return (d.link1 == a && d.link2 == b) || (d.link1 == b && d.link2 == a);
}

// link1 and link2 of an entry, or InputError at its line.
std::pair<std::string, std::string> entryLinks(const TiXmlElement* e, const std::string& source) {
  const char* a = e->Attribute("link1");
  const char* b = e->Attribute("link2");
  if (!a || !b || !*a || !*b)
    throw InputError(source, lineOf(e), std::string("<") + e->Value() +
                                            "> needs the attributes link1 and link2 (the two link names)");
  return {a, b};
}

}  // namespace

Srdf parseSrdf(const std::string& xml, const std::string& source) {
  checkXmlNesting(xml, source);
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error())
    throw InputError(source, document.ErrorRow() > 0 ? "line " + std::to_string(document.ErrorRow()) : "",
                     std::string("not a valid SRDF (XML): ") + document.ErrorDesc());
  const TiXmlElement* root = document.RootElement();
  if (!root || std::string(root->Value()) != "robot")
    throw InputError(source, "", "not an SRDF: expected a <robot name=\"...\"> root element");
  Srdf srdf;
  if (const char* name = root->Attribute("name")) srdf.robot_name = name;
  // Document order: a later entry for the same pair overrides an earlier one.
  for (const TiXmlElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Value();
    if (kind != "disable_collisions" && kind != "enable_collisions") continue;
    const auto links = entryLinks(e, source);
    const std::string& a = links.first;
    const std::string& b = links.second;
    auto& list = srdf.disabled;
    list.erase(std::remove_if(list.begin(), list.end(), [&](const DisabledCollision& d) { return samePair(d, a, b); }),
               list.end());
    if (kind == "disable_collisions") list.push_back({a, b, e->Attribute("reason") ? e->Attribute("reason") : ""});
  }
  return srdf;
}

Srdf readSrdf(const std::string& path) { return parseSrdf(readInputFile(path, "SRDF file"), path); }

void checkSrdfAgainstRobot(const Srdf& srdf, const RobotModel& model, const std::string& source) {
  if (!srdf.robot_name.empty() && srdf.robot_name != model.name())
    throw InputError(source, "<robot name=\"" + srdf.robot_name + "\">",
                     "the SRDF is for robot \"" + srdf.robot_name + "\", the URDF (" + model.source() +
                         ") is robot \"" + model.name() + "\": use the SRDF written for this URDF (rnsplan "
                         "collisions " + model.source() + " -o " + srdfPathForUrdf(model.source()) + ")");
  for (const DisabledCollision& d : srdf.disabled)
    for (const std::string* link : {&d.link1, &d.link2})
      if (!model.findFrame(*link))
        throw InputError(source, "<disable_collisions link1=\"" + d.link1 + "\" link2=\"" + d.link2 + "\">",
                         "robot \"" + model.name() + "\" has no link \"" + *link + "\"; its links: " +
                             joinNames(model.frameNames()));
}

std::string srdfText(const Srdf& srdf, const std::string& comment) {
  TiXmlDocument document;
  document.LinkEndChild(new TiXmlDeclaration("1.0", "", ""));
  if (!comment.empty()) {
    auto* note = new TiXmlComment();
    note->SetValue((" " + comment + " ").c_str());
    document.LinkEndChild(note);
  }
  auto* root = new TiXmlElement("robot");
  root->SetAttribute("name", srdf.robot_name.c_str());
  for (const DisabledCollision& d : srdf.disabled) {
    auto* e = new TiXmlElement("disable_collisions");
    e->SetAttribute("link1", d.link1.c_str());
    e->SetAttribute("link2", d.link2.c_str());
    if (!d.reason.empty()) e->SetAttribute("reason", d.reason.c_str());
    root->LinkEndChild(e);
  }
  document.LinkEndChild(root);
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  document.Accept(&printer);
  return printer.Str();
}

std::string srdfPathForUrdf(const std::string& urdf_path) {
  return std::filesystem::path(urdf_path).replace_extension(".srdf").string();
}

std::optional<std::string> srdfBesideUrdf(const std::string& urdf_path) {
  const std::string path = srdfPathForUrdf(urdf_path);
  std::error_code ec;
  if (path == urdf_path || !std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  return path;
}

}  // namespace rnsplan
