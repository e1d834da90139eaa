#include "problem/ParameterBox.hpp"

#include <algorithm>
#include <cmath>

namespace cdpr {

const char* parameterKey(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::E:
      return "E";
    case ParameterKind::L0:
      return "L0";
    case ParameterKind::PlatformMass:
      return "platform_mass";
    case ParameterKind::ExternalWrench:
      return "external_wrench";
    case ParameterKind::Winches:
      return "winches";
    case ParameterKind::Attachments:
      return "attachments";
    case ParameterKind::CenterOfMass:
      return "center_of_mass";
    case ParameterKind::LinearDensity:
      return "linear_density";
    case ParameterKind::IkClosure:
      return "ik_closure";
  }
  return "";
}

ParameterBox::ParameterBox(std::vector<BoxCoordinate> coordinates, int cables, int dof,
                           std::shared_ptr<const ClosureFamily> family)
    : coordinates_(std::move(coordinates)), cables_(cables), family_(std::move(family)) {
  for (const BoxCoordinate& c : coordinates_) {
    if (isLoad(c.kind)) loadSize_ = kLoadMass + dof;
    layout_.winches = layout_.winches || c.kind == ParameterKind::Winches;
    layout_.attachments = layout_.attachments || c.kind == ParameterKind::Attachments;
    layout_.densities = layout_.densities || c.kind == ParameterKind::LinearDensity;
    layout_.centerOfMass = layout_.centerOfMass || c.kind == ParameterKind::CenterOfMass;
  }
  if (layout_.winches || layout_.attachments || layout_.densities || layout_.centerOfMass)
    layout_.cables = cables;
  auto geometry = [&](int entry) { return 2 * cables_ + loadSize_ + entry; };
  for (const BoxCoordinate& c : coordinates_) {
    switch (c.kind) {
      case ParameterKind::E:
        columns_.push_back(parameterColumn(CableParameter::E, c.cable, cables_));
        break;
      case ParameterKind::L0:
        columns_.push_back(parameterColumn(CableParameter::L0, c.cable, cables_));
        break;
      case ParameterKind::PlatformMass:
        columns_.push_back(loadColumn(0, cables_));
        break;
      case ParameterKind::ExternalWrench:
        columns_.push_back(loadColumn(kLoadMass + c.cable, cables_));
        break;
      case ParameterKind::Winches:
        columns_.push_back(geometry(layout_.winch(c.cable, c.component)));
        break;
      case ParameterKind::Attachments:
        columns_.push_back(geometry(layout_.attachment(c.cable, c.component)));
        break;
      case ParameterKind::CenterOfMass:
        columns_.push_back(geometry(layout_.centerOfMassEntry(c.component)));
        break;
      case ParameterKind::LinearDensity:
        columns_.push_back(geometry(layout_.density(c.cable)));
        break;
      case ParameterKind::IkClosure:
        columns_.push_back(-1);
        break;
    }
  }
}

Eigen::VectorXd ParameterBox::nominalPoint() const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j) p[j] = coordinates_[j].nominal;
  return p;
}

Eigen::VectorXd ParameterBox::vertex(const std::vector<int>& signs) const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j)
    p[j] = signs[j] > 0 ? coordinates_[j].upper : coordinates_[j].lower;
  return p;
}

std::vector<int> ParameterBox::signsAt(const Eigen::VectorXd& point, double tolerance) const {
  std::vector<int> s;
  if (point.size() != size()) return s;
  for (int j = 0; j < size(); ++j) {
    const BoxCoordinate& q = coordinates_[j];
    const double slack = tolerance * q.width();
    if (std::abs(point[j] - q.upper) <= slack)
      s.push_back(1);
    else if (std::abs(point[j] - q.lower) <= slack)
      s.push_back(-1);
    else
      return {};
  }
  return s;
}

std::vector<ParameterKind> ParameterBox::kinds() const {
  std::vector<ParameterKind> k;
  for (const BoxCoordinate& q : coordinates_)
    if (!q.region && std::find(k.begin(), k.end(), q.kind) == k.end()) k.push_back(q.kind);
  return k;
}

bool ParameterBox::hasRegion() const {
  return std::any_of(coordinates_.begin(), coordinates_.end(),
                     [](const BoxCoordinate& c) { return c.region; });
}

bool ParameterBox::hasLengthRegion() const {
  return std::any_of(coordinates_.begin(), coordinates_.end(), [](const BoxCoordinate& c) {
    return c.region && c.kind == ParameterKind::L0;
  });
}

NominalSolution ParameterBox::familyMember(const Eigen::VectorXd& point) const {
  if (!family_) throw std::logic_error("a member of an IK family the box does not have");
  std::vector<double> values(static_cast<std::size_t>(family_->size()));
  for (int j = 0; j < size(); ++j)
    if (coordinates_[j].kind == ParameterKind::IkClosure) values[coordinates_[j].cable] = point[j];
  return family_->at(values);
}

std::vector<double> ParameterBox::familySlope(const Eigen::VectorXd& point) const {
  if (!family_) return {};
  const Eigen::MatrixXd s = family_->slope(familyMember(point));
  return std::vector<double>(s.data(), s.data() + s.size());
}

bool ParameterBox::moves(int j, int column) const {
  if (coordinates_[j].kind == ParameterKind::IkClosure)
    return column >= 0 && column < cables_;  // every L0 column
  return columns_[j] == column;
}

int ParameterBox::coordinateOfColumn(int column) const {
  for (int j = 0; j < size(); ++j)
    if (columns_[j] == column) return j;
  return -1;
}

Eigen::VectorXd ParameterBox::fromUnit(const double* x) const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j) p[j] = coordinates_[j].lower + x[j] * coordinates_[j].width();
  return p;
}

std::vector<double> ParameterBox::toUnit(const Eigen::VectorXd& point) const {
  std::vector<double> x(point.size());
  for (int j = 0; j < size(); ++j) {
    const BoxCoordinate& c = coordinates_[j];
    x[j] = c.width() > 0 ? (point[j] - c.lower) / c.width() : 0;
  }
  return x;
}

}  // namespace cdpr
