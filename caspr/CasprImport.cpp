#include "caspr/CasprImport.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

#include "io/JsonNode.hpp"
#include "io/RobotFile.hpp"
#include "model/CableParameters.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

namespace {

using Json = nlohmann::ordered_json;
using tinyxml2::XMLElement;

// One XML file, parsed, and the complaints about it: the file and the element's path.
class XmlFile {
 public:
  explicit XmlFile(std::string file) : file_(std::move(file)) {
    if (document_.LoadFile(file_.c_str()) != tinyxml2::XML_SUCCESS) {
      const bool missing = document_.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND;
      throw InputError(file_, "",
                       missing ? "cannot open the file"
                               : std::string("not a readable XML file (") + document_.ErrorName() +
                                     " at line " + std::to_string(document_.ErrorLineNum()) + ")");
    }
  }
  const XMLElement* root() const { return document_.RootElement(); }
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(file_, path, problem);
  }

  const XMLElement& child(const XMLElement& parent, const char* name,
                          const std::string& path) const {
    const XMLElement* e = parent.FirstChildElement(name);
    if (!e) fail(path, std::string("has no <") + name + "> element");
    return *e;
  }

  // The whitespace-separated numbers of an element's text, exactly `count` of them, finite.
  std::vector<double> numbers(const XMLElement& e, std::size_t count,
                              const std::string& path) const {
    const char* text = e.GetText();
    std::vector<double> values;
    std::istringstream in(text ? text : "");
    for (std::string word; in >> word;) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x)) fail(path, "\"" + word + "\" is not a finite number");
      values.push_back(x);
    }
    if (values.size() != count)
      fail(path, "expected " + std::to_string(count) + " numbers, found " +
                     std::to_string(values.size()));
    return values;
  }

 private:
  std::string file_;
  tinyxml2::XMLDocument document_;
};

bool startsWith(const char* text, const char* prefix) {
  return std::strncmp(text, prefix, std::strlen(prefix)) == 0;
}

// The rigid link of a bodies file: exactly one.
struct Body {
  std::string name;
  bool spatial = true;
  double mass = 0;
  std::vector<double> centerOfMass;  // x, y, z in the link's (joint) frame [m]
};

Body readBody(const XmlFile& xml) {
  const XMLElement* root = xml.root();
  if (root && std::strcmp(root->Name(), "bodies_system") == 0) root = root->FirstChildElement();
  if (!root || std::strcmp(root->Name(), "links") != 0)
    xml.fail("", "expected CASPR's <links> (or <bodies_system><links>) element");
  std::vector<const XMLElement*> links;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
    if (startsWith(e->Name(), "link")) links.push_back(e);
  if (links.size() != 1)
    xml.fail("links", "holds " + std::to_string(links.size()) +
                          " links; cdprbound models one rigid platform (a single-link model)");
  const XMLElement& link = *links.front();
  const std::string path = std::string("links/") + link.Name();
  if (std::strcmp(link.Name(), "link_rigid") != 0)
    xml.fail(path, "is not a rigid link (<link_rigid>)");
  Body body;
  body.name = link.Attribute("name") ? link.Attribute("name") : "";
  const XMLElement& joint = xml.child(link, "joint", path);
  const char* type = joint.Attribute("type");
  const std::string jointType = type ? type : "";
  if (startsWith(jointType.c_str(), "SPATIAL"))
    body.spatial = true;
  else if (jointType == "PLANAR_XZ")
    body.spatial = false;
  else
    xml.fail(path + "/joint",
             "joint type \"" + jointType +
                 "\": cdprbound takes a free platform (SPATIAL_..., or PLANAR_XZ: the vertical "
                 "plane of its planar robots)");
  const XMLElement& physical = xml.child(link, "physical", path);
  const std::string physicalPath = path + "/physical";
  body.mass = xml.numbers(xml.child(physical, "mass", physicalPath), 1, physicalPath + "/mass")[0];
  if (body.mass < 0) xml.fail(physicalPath + "/mass", "a mass must not be negative");
  body.centerOfMass = xml.numbers(xml.child(physical, "com_location", physicalPath), 3,
                                  physicalPath + "/com_location");
  // cdprbound's pose is the platform frame's origin in the base frame: the joint must sit at the
  // base frame's origin for CASPR's coordinates to mean the same.
  if (const XMLElement* parent = link.FirstChildElement("parent"))
    if (const XMLElement* location = parent->FirstChildElement("location"))
      for (double x : xml.numbers(*location, 3, path + "/parent/location"))
        if (x != 0)
          xml.fail(path + "/parent/location",
                   "the joint is not at the base frame's origin (cdprbound's pose is the "
                   "platform frame's position in the base frame)");
  return body;
}

struct Cable {
  std::vector<double> winch, attachment;  // base frame; platform (joint) frame [m]
  double forceMin = 0, forceMax = std::numeric_limits<double>::infinity();  // [N]
};

const XMLElement& chosenCableSet(const XmlFile& xml, const std::string& wanted) {
  const XMLElement* root = xml.root();
  if (!root || std::strcmp(root->Name(), "cables") != 0)
    xml.fail("", "expected CASPR's <cables> element");
  const char* fallback = root->Attribute("default_cable_set");
  const std::string id = !wanted.empty() ? wanted : fallback ? fallback : "";
  std::vector<const XMLElement*> sets;
  std::string ids;
  for (const XMLElement* e = root->FirstChildElement("cable_set"); e;
       e = e->NextSiblingElement("cable_set")) {
    sets.push_back(e);
    ids += std::string(ids.empty() ? "" : ", ") + (e->Attribute("id") ? e->Attribute("id") : "");
  }
  if (sets.empty()) xml.fail("cables", "holds no <cable_set>");
  if (id.empty() && sets.size() == 1) return *sets.front();
  for (const XMLElement* set : sets)
    if (set->Attribute("id") && id == set->Attribute("id")) return *set;
  xml.fail("cables", "no cable set \"" + id + "\" (the file has: " + ids + ")");
}

std::vector<Cable> readCables(const XmlFile& xml, const std::string& wanted,
                              const std::vector<double>& centerOfMass) {
  const XMLElement& set = chosenCableSet(xml, wanted);
  std::vector<Cable> cables;
  for (const XMLElement* e = set.FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (!startsWith(e->Name(), "cable")) continue;
    const std::string path = "cables/cable_set/" + std::string(e->Name()) + "[" +
                             std::to_string(cables.size() + 1) + "]";
    Cable cable;
    if (const XMLElement* properties = e->FirstChildElement("properties")) {
      if (const XMLElement* lo = properties->FirstChildElement("force_min"))
        cable.forceMin = xml.numbers(*lo, 1, path + "/properties/force_min")[0];
      if (const XMLElement* hi = properties->FirstChildElement("force_max"))
        cable.forceMax = xml.numbers(*hi, 1, path + "/properties/force_max")[0];
    }
    const char* reference = e->Attribute("attachment_reference");
    const bool fromCom = reference && std::strcmp(reference, "com") == 0;
    if (reference && !fromCom && std::strcmp(reference, "joint") != 0)
      xml.fail(path, std::string("attachment_reference \"") + reference +
                         "\" is neither \"joint\" nor \"com\"");
    const XMLElement& attachments = xml.child(*e, "attachments", path);
    int count = 0;
    for (const XMLElement* a = attachments.FirstChildElement("attachment"); a;
         a = a->NextSiblingElement("attachment"), ++count) {
      const std::string at = path + "/attachments/attachment[" + std::to_string(count + 1) + "]";
      const std::vector<double> link = xml.numbers(xml.child(*a, "link", at), 1, at + "/link");
      std::vector<double> location =
          xml.numbers(xml.child(*a, "location", at), 3, at + "/location");
      if (link[0] == 0) {
        cable.winch = location;
      } else if (link[0] == 1) {
        if (fromCom)
          for (int k = 0; k < 3; ++k) location[k] += centerOfMass[k];
        cable.attachment = location;
      } else {
        xml.fail(at + "/link", "a cable of a single-link model runs from link 0 to link 1");
      }
    }
    if (count != 2 || cable.winch.empty() || cable.attachment.empty())
      xml.fail(path + "/attachments",
               "a cable must have two attachments, one on link 0 (the winch) and one on link 1 "
               "(the platform); cdprbound's cables run straight from winch to platform");
    cables.push_back(cable);
  }
  if (cables.empty()) xml.fail("cables/cable_set", "holds no cable");
  return cables;
}

// A point as a robot file writes it: [x, z] planar (y must be 0), [x, y, z] spatial.
Json pointJson(const XmlFile& xml, const std::vector<double>& p, bool spatial,
               const std::string& path) {
  if (spatial) return Json{p[0], p[1], p[2]};
  if (p[1] != 0) xml.fail(path, "a point of a PLANAR_XZ model must have y = 0");
  return Json{p[0], p[2]};
}

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

nlohmann::ordered_json importCaspr(const CasprImportRequest& r) {
  if (!(r.diameter > 0)) throw InputError("--diameter", "", "must be positive [m]");
  if (!(r.linearDensity >= 0)) throw InputError("--linear-density", "", "must not be negative");
  if (!acceptedModulus(r.youngModulus)) throw InputError("--E", "", modulusProblem(r.youngModulus));
  const XmlFile bodies(r.bodiesFile);
  const Body body = readBody(bodies);
  const XmlFile cablesXml(r.cablesFile);
  const std::vector<Cable> cables = readCables(cablesXml, r.cableSet, body.centerOfMass);

  Json winches = Json::array(), attachments = Json::array(), limits = Json::array();
  for (std::size_t i = 0; i < cables.size(); ++i) {
    const std::string path = "cables/cable_set/cable[" + std::to_string(i + 1) + "]";
    winches.push_back(pointJson(cablesXml, cables[i].winch, body.spatial, path));
    attachments.push_back(pointJson(cablesXml, cables[i].attachment, body.spatial, path));
    limits.push_back(Json{cables[i].forceMin, cables[i].forceMax});
  }
  Json cableData{
      {"diameter", r.diameter}, {"linear_density", r.linearDensity}, {"E", r.youngModulus}};
  // One pair for every cable when they agree; none when CASPR gave no finite limits.
  const bool same = std::all_of(limits.begin(), limits.end(),
                                [&](const Json& pair) { return pair == limits.front(); });
  const bool bounded = std::all_of(cables.begin(), cables.end(),
                                   [](const Cable& c) { return std::isfinite(c.forceMax); });
  if (bounded) cableData["tension_limits"] = same ? limits.front() : limits;

  Json robot{{"name", !r.name.empty()      ? r.name
                      : !body.name.empty() ? body.name
                                           : "caspr"},
             {"description", "Imported from CASPR's model " + fileName(r.bodiesFile) + " and " +
                                 fileName(r.cablesFile) +
                                 ": winches, platform attachments, mass, centre of mass and the "
                                 "cables' force limits."},
             {"assumptions",
              "Cable diameter, linear density and Young modulus are not part of CASPR's "
              "model; they were given on the command line."},
             {"kind", body.spatial ? "spatial" : "planar"},
             {"winches", winches},
             {"platform",
              {{"attachments", attachments},
               {"center_of_mass", pointJson(bodies, body.centerOfMass, body.spatial,
                                            "links/link_rigid/physical/com_location")},
               {"mass", body.mass}}},
             {"cables", cableData},
             {"gravity", 9.81}};
  // Whatever the robot reader would refuse (too few cables, E out of range, ...) is refused here,
  // before anything is written; its messages name the flag's value as the robot's field.
  readRobot(JsonNode(robot, "import-caspr"));
  return robot;
}

}  // namespace cdpr
