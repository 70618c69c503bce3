// URDF text with replaced link inertias (see urdf_writer.hpp), through TinyXML, urdfdom's parser.
#include "model/urdf_writer.hpp"

#include <tinyxml.h>

#include <cstdio>
#include <filesystem>

#include "model/errors.hpp"
#include "model/input_file.hpp"

namespace rnsplan {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);
  return buf;
}

void setInertial(TiXmlElement& link, const MassProperties& mp) {
  while (TiXmlElement* old = link.FirstChildElement("inertial")) link.RemoveChild(old);
  TiXmlElement inertial("inertial");
  TiXmlElement origin("origin");
  origin.SetAttribute("xyz", number(mp.com.x()) + " " + number(mp.com.y()) + " " + number(mp.com.z()));
  origin.SetAttribute("rpy", "0 0 0");
  inertial.InsertEndChild(origin);
  TiXmlElement mass("mass");
  mass.SetAttribute("value", number(mp.mass));
  inertial.InsertEndChild(mass);
  TiXmlElement inertia("inertia");
  const Eigen::Matrix3d& I = mp.inertia_com;
  inertia.SetAttribute("ixx", number(I(0, 0)));
  inertia.SetAttribute("ixy", number(I(0, 1)));
  inertia.SetAttribute("ixz", number(I(0, 2)));
  inertia.SetAttribute("iyy", number(I(1, 1)));
  inertia.SetAttribute("iyz", number(I(1, 2)));
  inertia.SetAttribute("izz", number(I(2, 2)));
  inertial.InsertEndChild(inertia);
  if (TiXmlNode* first = link.FirstChild())
    link.InsertBeforeChild(first, inertial);
  else
    link.InsertEndChild(inertial);
}

// Every <mesh filename> under e that is a relative path: resolved against the URDF's folder,
// then written relative to the output folder.
void rebaseMeshes(TiXmlElement& e, const std::filesystem::path& from, const std::filesystem::path& to) {
  for (TiXmlElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Value()) == "mesh") {
      const char* file = c->Attribute("filename");
      if (file && std::string(file).find("://") == std::string::npos && std::filesystem::path(file).is_relative())
        c->SetAttribute("filename", std::filesystem::absolute(from / file).lexically_normal().lexically_relative(to).string());
    }
    rebaseMeshes(*c, from, to);
  }
}

}  // namespace

std::string urdfWithLinkInertias(const std::string& path, const std::vector<std::pair<std::string, MassProperties>>& links,
                                 const std::string& output_dir) {
  const std::string text = readInputFile(path, "URDF file");
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  TiXmlElement* root = doc.RootElement();
  if (doc.Error() || !root || std::string(root->Value()) != "robot")
    throw InputError(path, "", "not a URDF: expected XML with a <robot> root element");
  for (const auto& [name, mp] : links) {
    TiXmlElement* link = root->FirstChildElement("link");
    while (link && (!link->Attribute("name") || name != link->Attribute("name"))) link = link->NextSiblingElement("link");
    if (!link) throw InputError(path, "", "no <link name=\"" + name + "\">");
    setInertial(*link, mp);
  }
  const std::filesystem::path from = std::filesystem::absolute(std::filesystem::path(path).parent_path());
  rebaseMeshes(*root, from, std::filesystem::absolute(output_dir).lexically_normal());
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.CStr();
}

}  // namespace rnsplan
