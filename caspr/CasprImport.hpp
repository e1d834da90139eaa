// Robot files from CASPR's models (its *_bodies.xml and *_cables.xml): the geometry of a single
// rigid platform, its mass and centre of mass, the winch points and the cables' force limits.
// What CASPR does not hold (cable diameter, linear density, Young modulus) comes from the caller.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr {

struct CasprImportRequest {
  std::string bodiesFile, cablesFile;
  std::string cableSet;      // the id of the cable set; empty: the file's default_cable_set
  std::string name;          // of the robot; empty: the link's name
  double diameter = 0;       // [m]
  double linearDensity = 0;  // [kg/m]
  double youngModulus = 0;   // [Pa]
};

// The robot file (docs/formats.md), validated as a robot file is. A spatial joint (SPATIAL_*)
// gives a spatial robot, PLANAR_XZ a planar one (the vertical plane of cdprbound's planar robots).
// Throws InputError naming the XML file and the element for malformed XML, several links, a joint
// that is not a free platform, a cable that does not run from the base to the platform, ...
nlohmann::ordered_json importCaspr(const CasprImportRequest& request);

}  // namespace cdpr
