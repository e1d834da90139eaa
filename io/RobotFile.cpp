#include "io/RobotFile.hpp"

#include <functional>

#include "problem/InputError.hpp"

namespace cdpr {

namespace {

// A number for every cable, or a list with one per cable.
void readPerCable(const JsonNode& node, int n, const std::function<void(int, double)>& set,
                  double (JsonNode::*read)() const) {
  if (node.isArray()) {
    node.size(n, n);
    for (int i = 0; i < n; ++i) set(i, (node[static_cast<std::size_t>(i)].*read)());
  } else {
    const double x = (node.*read)();
    for (int i = 0; i < n; ++i) set(i, x);
  }
}

// [lo, hi] for every cable, or a list with one pair per cable [N].
void readTensionLimits(const JsonNode& node, Robot& robot) {
  const int n = robot.cableCount();
  const bool perCable = node.isArray() && node.size() > 0 && node[0].isArray();
  if (perCable) node.size(n, n);
  for (int i = 0; i < n; ++i) {
    const JsonNode pair = perCable ? node[static_cast<std::size_t>(i)] : node;
    const auto [lo, hi] = pair.range();
    if (lo < 0) pair.fail("a tension limit must not be negative, found " + pair.raw().dump());
    robot.cables[i].tensionMin = lo;
    robot.cables[i].tensionMax = hi;
  }
}

}  // namespace

void readCableData(const JsonNode& node, Robot& robot, bool requireAll) {
  node.allowOnly({"diameter", "linear_density", "E", "tension_limits"});
  const int n = robot.cableCount();
  robot.cables.resize(n);
  struct Field {
    const char* key;
    double CableProperties::*member;
    double (JsonNode::*read)() const;
  };
  const Field fields[] = {
      {"diameter", &CableProperties::diameter, &JsonNode::positive},
      {"linear_density", &CableProperties::linearDensity, &JsonNode::nonNegative},
      {"E", &CableProperties::youngModulus, &JsonNode::modulus}};
  for (const auto& f : fields) {
    const auto child = requireAll ? std::optional<JsonNode>(node[f.key]) : node.find(f.key);
    if (!child) continue;
    readPerCable(
        *child, n, [&](int i, double x) { robot.cables[i].*(f.member) = x; }, f.read);
  }
  if (auto limits = node.find("tension_limits")) readTensionLimits(*limits, robot);
}

Robot loadRobot(const std::string& file) {
  const nlohmann::ordered_json doc = JsonNode::parseFile(file);
  return readRobot(JsonNode(doc, file));
}

Robot readRobot(const JsonNode& root) {
  root.allowOnly(
      {"name", "description", "kind", "winches", "platform", "cables", "gravity", "assumptions"});
  Robot robot;
  const JsonNode kind = root["kind"];
  const std::string k = kind.string();
  if (k == "planar")
    robot.kind = RobotKind::Planar;
  else if (k == "spatial")
    robot.kind = RobotKind::Spatial;
  else
    kind.fail("must be \"planar\" or \"spatial\", found \"" + k + "\"");
  const int dim = robot.positionCount();

  const JsonNode winches = root["winches"];
  const std::size_t n = winches.size(static_cast<std::size_t>(robot.dof()), 64);
  for (std::size_t i = 0; i < n; ++i) robot.winches.push_back(winches[i].point(dim));

  const JsonNode platform = root["platform"];
  platform.allowOnly({"attachments", "center_of_mass", "mass", "external_wrench"});
  const JsonNode attachments = platform["attachments"];
  attachments.size(n, n);
  for (std::size_t i = 0; i < n; ++i) robot.attachments.push_back(attachments[i].point(dim));
  if (auto g = platform.find("center_of_mass")) robot.centerOfMass = g->point(dim);
  robot.mass = platform["mass"].nonNegative();
  if (auto w = platform.find("external_wrench")) {
    // planar [f_x, f_z, m_y], spatial [f_x, f_y, f_z, m_x, m_y, m_z]; at G, world frame.
    w->size(robot.dof(), robot.dof());
    if (dim == 2) {
      robot.externalForce = {(*w)[0].number(), 0, (*w)[1].number()};
      robot.externalMoment = {0, (*w)[2].number(), 0};
    } else {
      robot.externalForce = {(*w)[0].number(), (*w)[1].number(), (*w)[2].number()};
      robot.externalMoment = {(*w)[3].number(), (*w)[4].number(), (*w)[5].number()};
    }
  }
  readCableData(root["cables"], robot, true);
  if (auto g = root.find("gravity")) robot.gravity = g->nonNegative();
  return robot;
}

}  // namespace cdpr
