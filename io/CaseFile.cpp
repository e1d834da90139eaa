#include "io/CaseFile.hpp"

#include <cmath>
#include <filesystem>

#include "io/JsonNode.hpp"
#include "io/RobotFile.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

namespace {

Eigen::VectorXd readPose(const JsonNode& node, const Robot& robot) {
  const auto& names = poseCoordinateNames(robot.kind);
  node.requireObject();
  for (const auto& item : node.raw().items()) {
    bool known = false;
    for (const auto& n : names) known = known || item.key() == n;
    if (!known) node[item.key()].fail("unknown pose coordinate for this robot");
  }
  const int positions = robot.positionCount();
  Eigen::VectorXd pose(names.size());
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto child = node.find(names[j]);
    if (static_cast<int>(j) < positions && !child) node[names[j]];  // throws "missing"
    pose[j] = child ? child->number() : 0.0;
  }
  return pose;
}

// A closure value is a number, or a range [lo, hi] that makes the IK family over it a region of
// nominal states (ranges: one IkClosure region entry each, `cable` the closure entry). A range's
// IK starts at its bound where the cable is most taut: the shorter rest length, the larger force.
std::vector<ClosureCondition> readClosure(const JsonNode& node, int cables,
                                          std::vector<ParameterUncertainty>& ranges) {
  std::vector<ClosureCondition> closure;
  const std::size_t count = node.size();
  for (std::size_t c = 0; c < count; ++c) {
    const JsonNode entry = node[c];
    entry.requireObject();
    ClosureCondition cond;
    cond.cable = entry["cable"].integer(1, cables) - 1;
    int kinds = 0;
    for (const auto& item : entry.raw().items()) {
      if (item.key() == "cable") continue;
      if (!parseClosureKey(item.key(), cond.kind))
        entry[item.key()].fail(
            "unknown closure quantity (expected L0, Fx, Fz, tension_A or "
            "tension_B)");
      const JsonNode value = entry[item.key()];
      const bool signed_ = cond.kind == ClosureKind::Fz;
      if (value.isArray()) {
        ParameterUncertainty u;
        u.kind = ParameterKind::IkClosure;
        u.cable = static_cast<int>(c);
        u.form = ParameterUncertainty::Form::Range;
        u.field = value.path();
        std::tie(u.a, u.b) = value.range();
        if (!signed_ && !(u.a > 0)) value.fail("the range's lower bound must be positive");
        const bool lower = cond.kind == ClosureKind::L0 || std::abs(u.a) > std::abs(u.b);
        cond.value = lower ? u.a : u.b;
        ranges.push_back(u);
      } else {
        cond.value = signed_ ? value.number() : value.positive();
      }
      ++kinds;
    }
    if (kinds != 1) entry.fail("a closure entry fixes exactly one quantity of one cable");
    closure.push_back(cond);
  }
  return closure;
}

// One uncertainty object: {"relative": [lo, hi]} or {"range": [lo, hi]} for E, the platform
// mass and a linear density; {"plus_minus": d} or {"offset": [lo, hi]} for L0.
ParameterUncertainty readOne(const JsonNode& node, ParameterKind kind, int cable) {
  using Form = ParameterUncertainty::Form;
  ParameterUncertainty u;
  u.kind = kind;
  u.cable = cable;
  u.field = node.path();
  if (kind == ParameterKind::E || kind == ParameterKind::PlatformMass ||
      kind == ParameterKind::LinearDensity) {
    node.allowOnly({"relative", "range"});
    if (node.has("relative") == node.has("range"))
      node.fail("give exactly one of \"relative\" and \"range\"");
    const bool relative = node.has("relative");
    const JsonNode r = node[relative ? "relative" : "range"];
    std::tie(u.a, u.b) = r.range();
    u.form = relative ? Form::Relative : Form::Range;
    if (kind != ParameterKind::PlatformMass) {
      if (relative && !(1.0 + u.a > 0)) r.fail("a relative lower bound must be above -1");
      if (!relative && !(u.a > 0))
        r.fail(kind == ParameterKind::E ? "E bounds must be positive"
                                        : "linear density bounds must be positive");
    } else {
      if (relative && !(1.0 + u.a >= 0)) r.fail("a relative lower bound must be -1 or above");
      if (!relative && !(u.a >= 0)) r.fail("mass bounds must not be negative");
    }
  } else {
    node.allowOnly({"plus_minus", "offset"});
    if (node.has("plus_minus") == node.has("offset"))
      node.fail("give exactly one of \"plus_minus\" and \"offset\"");
    if (node.has("plus_minus")) {
      u.form = Form::PlusMinus;
      u.a = node["plus_minus"].nonNegative();
    } else {
      u.form = Form::Offset;
      std::tie(u.a, u.b) = node["offset"].range();
    }
  }
  return u;
}

// {"range": [[lo, hi], ...]}: one pair per component of the wrench (CableTerms::wrench order).
void readWrench(const JsonNode& node, int dof, std::vector<ParameterUncertainty>& out) {
  node.allowOnly({"range"});
  const JsonNode pairs = node["range"];
  pairs.size(dof, dof);
  for (int k = 0; k < dof; ++k) {
    ParameterUncertainty u;
    u.kind = ParameterKind::ExternalWrench;
    u.cable = k;
    u.form = ParameterUncertainty::Form::Range;
    const JsonNode pair = pairs[static_cast<std::size_t>(k)];
    u.field = pair.path();
    std::tie(u.a, u.b) = pair.range();
    out.push_back(u);
  }
}

// The world (or platform) coordinates a point of this robot has: planar x and z, spatial x, y, z.
std::vector<int> pointComponents(int dof) {
  return dof == 3 ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
}

// One point's uncertainty: {"plus_minus": d} for each of its coordinates, or {"offset": [[lo,
// hi], ...]}, one pair per coordinate.
void readPoint(const JsonNode& node, ParameterKind kind, int point, int dof,
               std::vector<ParameterUncertainty>& out) {
  using Form = ParameterUncertainty::Form;
  node.allowOnly({"plus_minus", "offset"});
  if (node.has("plus_minus") == node.has("offset"))
    node.fail("give exactly one of \"plus_minus\" and \"offset\"");
  const std::vector<int> components = pointComponents(dof);
  const bool plusMinus = node.has("plus_minus");
  const JsonNode value = node[plusMinus ? "plus_minus" : "offset"];
  if (!plusMinus) value.size(components.size(), components.size());
  for (std::size_t k = 0; k < components.size(); ++k) {
    ParameterUncertainty u;
    u.kind = kind;
    u.cable = point;
    u.component = components[k];
    if (plusMinus) {
      u.form = Form::PlusMinus;
      u.field = value.path();
      u.a = value.nonNegative();
    } else {
      const JsonNode pair = value[k];
      u.form = Form::Offset;
      u.field = pair.path();
      std::tie(u.a, u.b) = pair.range();
    }
    out.push_back(u);
  }
}

// Winches or attachments: one object for every point, or a list with one (or null) per point.
void readPoints(const JsonNode& child, ParameterKind kind, int cables, int dof,
                std::vector<ParameterUncertainty>& out) {
  if (child.isArray()) {
    child.size(cables, cables);
    for (int i = 0; i < cables; ++i) {
      const JsonNode one = child[static_cast<std::size_t>(i)];
      if (!one.raw().is_null()) readPoint(one, kind, i, dof, out);
    }
  } else {
    for (int i = 0; i < cables; ++i) readPoint(child, kind, i, dof, out);
  }
}

// E, L0 or mu: one object for every cable, or a list with one object (or null) per cable.
void readPerCable(const JsonNode& child, ParameterKind kind, int cables,
                  std::vector<ParameterUncertainty>& out) {
  if (child.isArray()) {
    child.size(cables, cables);
    for (int i = 0; i < cables; ++i) {
      const JsonNode one = child[static_cast<std::size_t>(i)];
      if (one.raw().is_null()) continue;  // no uncertainty on this cable
      out.push_back(readOne(one, kind, i));
    }
  } else {
    for (int i = 0; i < cables; ++i) out.push_back(readOne(child, kind, i));
  }
}

// Kind by kind in the order written (the box's coordinates follow it), cable by cable.
void readUncertainty(const JsonNode& node, int cables, int dof,
                     std::vector<ParameterUncertainty>& out) {
  node.allowOnly({"E", "L0", "platform_mass", "external_wrench", "winches", "attachments",
                  "center_of_mass", "linear_density"});
  for (const auto& entry : node.raw().items()) {
    const std::string& key = entry.key();
    const JsonNode child = node[key];
    if (key == "E")
      readPerCable(child, ParameterKind::E, cables, out);
    else if (key == "L0")
      readPerCable(child, ParameterKind::L0, cables, out);
    else if (key == "linear_density")
      readPerCable(child, ParameterKind::LinearDensity, cables, out);
    else if (key == "platform_mass")
      out.push_back(readOne(child, ParameterKind::PlatformMass, 0));
    else if (key == "winches")
      readPoints(child, ParameterKind::Winches, cables, dof, out);
    else if (key == "attachments")
      readPoints(child, ParameterKind::Attachments, cables, dof, out);
    else if (key == "center_of_mass")
      readPoint(child, ParameterKind::CenterOfMass, 0, dof, out);
    else
      readWrench(child, dof, out);
  }
}

}  // namespace

CaseDefinition loadCase(const std::string& file) {
  const nlohmann::ordered_json doc = JsonNode::parseFile(file);
  return readCase(JsonNode(doc, file), std::filesystem::path(file).stem().string());
}

CaseDefinition readCase(const JsonNode& root, const std::string& defaultName) {
  const std::string& file = root.file();
  root.allowOnly({"name", "description", "robot", "cables", "platform_mass", "pose", "ik_closure",
                  "L0", "uncertainty", "region", "alpha"});
  CaseDefinition c;
  c.file = file;
  c.name = root.has("name") ? root["name"].string() : defaultName;
  if (c.name.empty()) root["name"].fail("a case's name must not be empty");
  c.robot = loadRobot(root["robot"].relativeFile("robot"));
  const int n = c.robot.cableCount();
  if (auto cables = root.find("cables")) readCableData(*cables, c.robot, false);
  if (auto m = root.find("platform_mass")) c.robot.mass = m->nonNegative();
  c.pose = readPose(root["pose"], c.robot);

  if (auto lengths = root.find("L0")) {
    if (root.has("ik_closure")) root["ik_closure"].fail("give either \"L0\" or \"ik_closure\"");
    lengths->size(n, n);
    std::vector<double> L0;
    for (int i = 0; i < n; ++i) L0.push_back((*lengths)[static_cast<std::size_t>(i)].positive());
    c.L0 = L0;
  } else {
    const int r = c.robot.redundancy();
    if (r > 0 || root.has("ik_closure")) {
      const JsonNode closure = root["ik_closure"];
      c.closure = readClosure(closure, n, c.region);
      if (static_cast<int>(c.closure.size()) != r)
        closure.fail("the robot has " + std::to_string(n) + " cables and " +
                     std::to_string(c.robot.dof()) + " degrees of freedom, so the closure needs " +
                     std::to_string(r) + " entries, found " + std::to_string(c.closure.size()));
    }
  }
  if (auto u = root.find("uncertainty")) readUncertainty(*u, n, c.robot.dof(), c.uncertainty);
  if (auto region = root.find("region")) {
    region->allowOnly({"L0"});
    if (!c.region.empty())
      region->fail(
          "a region of rest lengths and a range of ik_closure both give the nominal states: "
          "give one");
    readPerCable((*region)["L0"], ParameterKind::L0, n, c.region);
  }
  if (auto a = root.find("alpha")) c.alpha = a->positive();
  return c;
}

}  // namespace cdpr
