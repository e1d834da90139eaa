// The box P of uncertain parameters (model.md section 4): each coordinate is one cable's E, L0 or
// linear density, one coordinate of a winch point, of an attachment or of the centre of mass,
// the platform's mass or one component of an external wrench, between two bounds. It holds the one
// map between its coordinates and the model's parameters (CableParameters, H_p's columns), for
// doubles at a point and intervals over a sub-box alike, and the scaling of its coordinates to [0,
// 1] that the optimisation backends iterate on.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kinematics/ClosureFamily.hpp"
#include "model/CableParameters.hpp"

namespace cdpr {

enum class ParameterKind {
  E,
  L0,
  PlatformMass,
  ExternalWrench,
  Winches,
  Attachments,
  CenterOfMass,
  LinearDensity,
  IkClosure
};

// "E", "L0", "platform_mass", "external_wrench", "winches", "attachments", "center_of_mass",
// "linear_density", "ik_closure": as in case files and JSON.
const char* parameterKey(ParameterKind kind);
// Whether the kind is a load on the platform (CableParametersOf::load), not a cable's.
inline bool isLoad(ParameterKind kind) {
  return kind == ParameterKind::PlatformMass || kind == ParameterKind::ExternalWrench;
}
// Whether the kind is part of the robot's geometry (CableParametersOf::geometry).
inline bool isGeometry(ParameterKind kind) {
  return kind == ParameterKind::Winches || kind == ParameterKind::Attachments ||
         kind == ParameterKind::CenterOfMass || kind == ParameterKind::LinearDensity;
}
// Whether a coordinate of the kind is one coordinate of a point (BoxCoordinate::component).
inline bool isPointCoordinate(ParameterKind kind) {
  return kind == ParameterKind::Winches || kind == ParameterKind::Attachments ||
         kind == ParameterKind::CenterOfMass;
}

struct BoxCoordinate {
  ParameterKind kind = ParameterKind::E;
  // 0-based: the cable (or winch), or the wrench's component (CableTerms::wrench order).
  int cable = 0;
  double lower = 0;  // [Pa], [m], [kg], [kg/m], [N] or [N m]
  double upper = 0;
  double nominal = 0;  // the value of the nominal solution (the robot's own for a point)
  int component = 0;   // of a point: its coordinate, 0 x, 1 y, 2 z (in the point's frame)
  // A coordinate of the region of nominal states, not of the uncertainty. An L0 [m]: the model's
  // rest length is the cable's uncertain one (or nominal) plus the region's offset from nominal,
  // and the error is measured from the branch at the region's point (referencePoint). An
  // IkClosure (cable: the IK family's varying entry k, ClosureFamily::entry): a closure value
  // [N] or [m], whose family member's rest lengths replace the nominal ones under the
  // uncertainty's offsets; the error is measured from the nominal pose, every member's own.
  bool region = false;
  double width() const { return upper - lower; }
};

class ParameterBox {
 public:
  ParameterBox() = default;
  // cables and dof: the robot's, which fix the model's parameter vector.
  // family: the IK family the box's IkClosure coordinates range over (null without).
  ParameterBox(std::vector<BoxCoordinate> coordinates, int cables, int dof,
               std::shared_ptr<const ClosureFamily> family = nullptr);

  int size() const { return static_cast<int>(coordinates_.size()); }
  const BoxCoordinate& operator[](int j) const { return coordinates_[j]; }
  const std::vector<BoxCoordinate>& coordinates() const { return coordinates_; }

  Eigen::VectorXd nominalPoint() const;
  // The vertex of sign vector s (+1: upper bound, -1: lower bound).
  Eigen::VectorXd vertex(const std::vector<int>& signs) const;
  // The sign vector of a point that is a vertex (each coordinate within tolerance * width of a
  // bound), else empty.
  std::vector<int> signsAt(const Eigen::VectorXd& point, double tolerance = 0) const;
  // The uncertainty's kinds present (not the region's), in the order of their first coordinates.
  std::vector<ParameterKind> kinds() const;
  // Whether some coordinates are a region of nominal states (lengths or an IK family).
  bool hasRegion() const;
  // Whether some are a region of rest lengths: errors measured from a reference of their own.
  bool hasLengthRegion() const;

  // The IK family over the IkClosure coordinates, null without.
  const ClosureFamily* family() const { return family_.get(); }
  const std::shared_ptr<const ClosureFamily>& sharedFamily() const { return family_; }
  // The family's member at the point's closure values (the start without a family).
  NominalSolution familyMember(const Eigen::VectorXd& point) const;
  // d L0 / d closure value at the point: cables x family size, column-major (empty without).
  std::vector<double> familySlope(const Eigen::VectorXd& point) const;
  // The H_p columns coordinate j moves and by how much per unit of it: its own column by 1, or
  // for a closure value every cable's L0 by the family's slope (given as familySlope returns it,
  // or as its enclosure).
  template <typename S>
  std::vector<std::pair<int, S>> movesOf(int j, const std::vector<S>& slope) const;
  // Whether coordinate j moves H_p's column.
  bool moves(int j, int column) const;
  // A derivative by H_p column (anything indexable) taken to the box's coordinates.
  template <typename S, typename ByColumn>
  std::vector<S> toCoordinates(const ByColumn& byColumn, const std::vector<S>& slope) const;
  // The point the error at `point` is measured from: its region coordinates, every uncertainty
  // coordinate at its nominal value (an Eigen vector or a box of intervals alike).
  template <typename Point>
  Point referencePoint(const Point& point) const;
  // Every side as an S(lower, upper): the box in intervals.
  template <typename S>
  std::vector<S> sides() const;
  // The central part of the box: each side shrunk about its middle to that fraction of it.
  template <typename S>
  std::vector<S> centralSides(double fraction) const;

  // The map. The column of the model's parameter vector (H_p) that coordinate j moves (-1 for a
  // closure value, which moves every length: movesOf), and the coordinate of a column (-1 when
  // the box does not move it alone).
  int column(int j) const { return columns_[j]; }
  // The entry of CableParametersOf::load that a load coordinate j moves.
  int loadEntry(int j) const { return columns_[j] - 2 * cables_; }
  // The entry of CableParametersOf::geometry that a geometry coordinate j moves.
  int geometryEntry(int j) const { return columns_[j] - 2 * cables_ - loadSize_; }
  int coordinateOfColumn(int column) const;
  // The model's parameters at a point of the box (doubles or intervals, any indexable point);
  // the parameters the box does not hold stay at their nominal values. A load or geometry
  // coordinate gives its entry the offset from the coordinate's nominal value, and so does a
  // region coordinate to its cable's rest length. With an IK family the member's rest lengths
  // replace the nominal ones: found here at a point of doubles, given (familyLengths, [m]) for
  // any other scalar.
  template <typename S, typename Point>
  CableParametersOf<S> at(const CableParameters& nominal, const Point& point,
                          const std::vector<S>* familyLengths = nullptr) const;
  CableParameters at(const CableParameters& nominal, const Eigen::VectorXd& point) const {
    return at<double>(nominal, point);
  }

  // Scaled coordinates x in [0, 1]^n: p = lower + x * width (a point coordinate has width 0).
  Eigen::VectorXd fromUnit(const double* x) const;
  std::vector<double> toUnit(const Eigen::VectorXd& point) const;

 private:
  std::vector<BoxCoordinate> coordinates_;
  std::vector<int> columns_;
  int cables_ = 0;
  int loadSize_ = 0;       // CableParametersOf::load's size at a point: 0, or kLoadMass + dof
  GeometryLayout layout_;  // the geometry sections the box varies: its points' layout
  std::shared_ptr<const ClosureFamily> family_;
};

template <typename S>
std::vector<S> ParameterBox::sides() const {
  std::vector<S> s;
  for (const BoxCoordinate& c : coordinates_) s.emplace_back(c.lower, c.upper);
  return s;
}

template <typename S>
std::vector<S> ParameterBox::centralSides(double fraction) const {
  std::vector<S> s;
  for (const BoxCoordinate& c : coordinates_) {
    const double middle = 0.5 * (c.lower + c.upper), half = 0.5 * fraction * (c.upper - c.lower);
    s.emplace_back(middle - half, middle + half);
  }
  return s;
}

template <typename Point>
Point ParameterBox::referencePoint(const Point& point) const {
  Point r = point;
  for (int j = 0; j < size(); ++j)
    if (!coordinates_[j].region) r[j] = coordinates_[j].nominal;
  return r;
}

template <typename S>
std::vector<std::pair<int, S>> ParameterBox::movesOf(int j, const std::vector<S>& slope) const {
  const BoxCoordinate& c = coordinates_[j];
  if (c.kind != ParameterKind::IkClosure) return {{columns_[j], S(1.0)}};
  std::vector<std::pair<int, S>> moves;
  for (int i = 0; i < cables_; ++i)
    moves.emplace_back(parameterColumn(CableParameter::L0, i, cables_),
                       slope[static_cast<std::size_t>(i + cables_ * c.cable)]);
  return moves;
}

template <typename S, typename ByColumn>
std::vector<S> ParameterBox::toCoordinates(const ByColumn& byColumn,
                                           const std::vector<S>& slope) const {
  std::vector<S> d;
  for (int j = 0; j < size(); ++j) {
    S sum(0.0);
    for (const auto& [column, by] : movesOf(j, slope)) sum += byColumn[column] * by;
    d.push_back(sum);
  }
  return d;
}

template <typename S, typename Point>
CableParametersOf<S> ParameterBox::at(const CableParameters& nominal, const Point& point,
                                      const std::vector<S>* familyLengths) const {
  CableParametersOf<S> p{std::vector<S>(nominal.L0.begin(), nominal.L0.end()),
                         std::vector<S>(nominal.E.begin(), nominal.E.end()),
                         std::vector<S>(nominal.load.begin(), nominal.load.end()),
                         std::vector<S>(nominal.geometry.begin(), nominal.geometry.end()),
                         nominal.layout};
  if (loadSize_ > 0 && p.load.empty()) p.load.assign(loadSize_, S(0.0));
  if (layout_.size() > 0) {
    if (!p.geometry.empty() && !(nominal.layout == layout_))
      throw std::logic_error("parameters with another geometry layout than the box's");
    p.layout = layout_;
    if (p.geometry.empty()) p.geometry.assign(static_cast<std::size_t>(layout_.size()), S(0.0));
  }
  if (family_) {
    std::vector<S> found;
    if (!familyLengths) {
      if constexpr (std::is_same_v<S, double>) {
        Eigen::VectorXd x(size());
        for (int j = 0; j < size(); ++j) x[j] = point[j];
        found = familyMember(x).parameters.L0;
        familyLengths = &found;
      } else {
        throw std::logic_error("the IK family's lengths over a box are the caller's to enclose");
      }
    }
    // The nominal lengths are the family's start: the member's replace them.
    p.L0 = *familyLengths;
  }
  for (int j = 0; j < size(); ++j) {
    const BoxCoordinate& c = coordinates_[j];
    if (c.region) continue;
    if (isLoad(c.kind))
      p.load[loadEntry(j)] = point[j] - c.nominal;
    else if (isGeometry(c.kind))
      p.geometry[geometryEntry(j)] = point[j] - c.nominal;
    else if (c.kind == ParameterKind::E)
      p.E[c.cable] = point[j];
    else if (family_)  // an encoder's error on the member's length
      p.L0[c.cable] += point[j] - c.nominal;
    else
      p.L0[c.cable] = point[j];
  }
  // After the uncertain lengths, which they shift.
  for (int j = 0; j < size(); ++j)
    if (coordinates_[j].region && coordinates_[j].kind == ParameterKind::L0)
      p.L0[coordinates_[j].cable] += point[j] - coordinates_[j].nominal;
  return p;
}

}  // namespace cdpr
