#include "io/ResultJson.hpp"

#include "model/CableTerms.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {

namespace {

// A point's coordinates as the robot's files give them: planar [x, z], spatial [x, y, z].
nlohmann::ordered_json pointJson(const Robot& robot, const Vec3<double>& a) {
  if (robot.kind == RobotKind::Planar) return {a[0], a[2]};
  return {a[0], a[1], a[2]};
}

}  // namespace

nlohmann::ordered_json poseJson(RobotKind kind, const Eigen::VectorXd& pose) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  const auto& names = poseCoordinateNames(kind);
  for (std::size_t k = 0; k < names.size(); ++k) j[names[k]] = pose[static_cast<int>(k)];
  return j;
}

nlohmann::ordered_json configurationJson(const Robot& robot, const Configuration& c,
                                         const CableParameters& p, double residual) {
  nlohmann::ordered_json forces = nlohmann::ordered_json::array(),
                         tA = nlohmann::ordered_json::array(), tB = nlohmann::ordered_json::array();
  for (int i = 0; i < robot.cableCount(); ++i) {
    const double Fx = c.forces(i, 0), Fz = c.forces(i, 1);
    forces.push_back({Fx, Fz});
    tA.push_back(tensionAtWinch(Fx, Fz, p.L0[i], weightPerLength(robot, i, p)));
    tB.push_back(tensionAtPlatform(Fx, Fz));
  }
  return {{"pose", poseJson(robot.kind, c.pose)},
          {"L0", p.L0},
          {"E", p.E},
          {"forces", forces},
          {"tension_A", tA},
          {"tension_B", tB},
          {"residual", residual}};
}

nlohmann::ordered_json boxPointJson(const ExtremaProblem& problem, const Eigen::VectorXd& point) {
  const CableParameters p = problem.box.at(problem.nominal.parameters, point);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  const Robot& robot = problem.robot;
  for (ParameterKind kind : problem.box.kinds()) {
    switch (kind) {
      case ParameterKind::E:
        j["E"] = p.E;
        break;
      case ParameterKind::L0:
        j["L0"] = p.L0;
        break;
      case ParameterKind::PlatformMass:  // the load is the change from the robot's own
        j["platform_mass"] = {robot.mass + p.load[0]};
        break;
      case ParameterKind::ExternalWrench: {
        std::vector<double> w;
        for (int k = 0; k < robot.dof(); ++k)
          w.push_back(robot.externalWrenchComponent(k) + p.load[kLoadMass + k]);
        j["external_wrench"] = w;
        break;
      }
      case ParameterKind::Winches:
      case ParameterKind::Attachments: {
        const bool winches = kind == ParameterKind::Winches;
        nlohmann::ordered_json points = nlohmann::ordered_json::array();
        for (int i = 0; i < robot.cableCount(); ++i) {
          const CableMounting<double> m = mountingWith(robot, i, p);
          points.push_back(pointJson(robot, winches ? m.A : m.b));
        }
        j[winches ? "winches" : "attachments"] = points;
        break;
      }
      case ParameterKind::CenterOfMass:
        j["center_of_mass"] = pointJson(robot, centerOfMassWith(robot, p));
        break;
      case ParameterKind::LinearDensity: {
        std::vector<double> mu;
        for (int i = 0; i < robot.cableCount(); ++i)
          mu.push_back(robot.cables[i].linearDensity + geometryOffset(p, p.layout.density(i)));
        j["linear_density"] = mu;
        break;
      }
      case ParameterKind::IkClosure:  // a region's, written under "region"
        break;
    }
  }
  return j;
}

void putBoxPoint(nlohmann::ordered_json& j, const ExtremaProblem& problem,
                 const Eigen::VectorXd* point) {
  j["params"] = point ? boxPointJson(problem, *point) : nlohmann::ordered_json(nullptr);
  if (!problem.box.hasRegion()) return;
  if (!point) {
    j["region"] = nullptr;
    return;
  }
  const CableParameters reference =
      problem.box.at(problem.nominal.parameters, problem.box.referencePoint(*point));
  j["region"] = nlohmann::ordered_json::object();
  if (problem.box.family()) {
    std::vector<double> values;
    for (int k = 0; k < problem.box.size(); ++k)
      if (problem.box[k].kind == ParameterKind::IkClosure) values.push_back((*point)[k]);
    j["region"]["ik_closure"] = values;
  }
  j["region"]["L0"] = reference.L0;
}

nlohmann::ordered_json nominalJson(const ExtremaProblem& problem) {
  const auto& nominal = problem.nominal;
  nlohmann::ordered_json forces = nlohmann::ordered_json::array();
  for (int i = 0; i < nominal.configuration.forces.rows(); ++i)
    forces.push_back({nominal.configuration.forces(i, 0), nominal.configuration.forces(i, 1)});
  return {{"pose", poseJson(problem.robot.kind, nominal.configuration.pose)},
          {"L0", nominal.parameters.L0},
          {"forces", forces}};
}

nlohmann::ordered_json extremaJson(const std::string& caseName, const ExtremaProblem& problem,
                                   const ExtremaResult& result) {
  nlohmann::ordered_json doc{
      {"case", caseName}, {"backend", result.backend}, {"nominal", nominalJson(problem)}};
  if (!result.ok) {
    doc["status"] = "failed";
    doc["message"] = result.message;
    doc["time_s"] = result.seconds;
    return doc;
  }
  auto point = [&](const ExtremumPoint& e) {
    nlohmann::ordered_json j{{"value", e.value}};
    putBoxPoint(j, problem, &e.point);
    if (!e.vertex.empty()) j["vertex"] = e.vertex;
    if (!e.note.empty()) j["note"] = e.note;
    return j;
  };
  nlohmann::ordered_json extrema = nlohmann::ordered_json::object();
  const auto& names = poseCoordinateNames(problem.robot.kind);
  for (std::size_t k = 0; k < result.extrema.size(); ++k)
    extrema[names[k]] = {{"min", point(result.extrema[k].min)},
                         {"max", point(result.extrema[k].max)}};
  doc["extrema"] = extrema;
  doc["status"] = "ok";
  doc["time_s"] = result.seconds;
  doc["alpha"] = problem.alpha;
  doc["parameters"] = problem.box.size();
  doc["evaluations"] = result.evaluations;
  return doc;
}

}  // namespace cdpr
