#include "certify/FamilyEnclosure.hpp"

#include <Eigen/LU>
#include <map>

#include "certify/Krawczyk.hpp"
#include "model/InverseKinematicsAssembly.hpp"
#include "model/InverseKinematicsSystem.hpp"
#include "model/ModelError.hpp"

namespace cdpr {

namespace {

// The family's IK system at its pose, in intervals: G(V; C) and, if asked, G_v(V).
class IntervalInverseKinematics {
 public:
  IntervalInverseKinematics(const ClosureFamily& family, const std::vector<Interval>& values)
      : family_(family), values_(family.closure().size()) {
    const auto& closure = family.closure();
    for (std::size_t e = 0; e < closure.size(); ++e) values_[e] = Interval(closure[e].value);
    for (int k = 0; k < family.size(); ++k) values_[family.entry(k)] = values[k];
  }
  int size() const { return 3 * family_.start().parameters.L0.size(); }
  IntervalVector residual(const IntervalVector& V) const {
    IntervalVector G(size());
    evaluate(V.data(), values_.data(), G.data(), static_cast<Interval*>(nullptr));
    return G;
  }
  IntervalMatrix jacobian(const IntervalVector& V) const {
    IntervalVector G(size());
    IntervalMatrix J(size(), size());
    evaluate(V.data(), values_.data(), G.data(), J.a.data());
    return J;
  }
  // The derivative of G_v over V along each column l of Y (at most kDirections): dG_v[l].
  static constexpr int kDirections = 3;
  std::vector<IntervalMatrix> jacobianAlong(const IntervalVector& V,
                                            const IntervalMatrix& Y) const {
    using S = Dual<Interval, kDirections>;
    const int N = size();
    std::vector<S> v(N), G(N), J(static_cast<std::size_t>(N) * N);
    for (int j = 0; j < N; ++j) {
      v[j] = S(V[j]);
      for (int l = 0; l < Y.cols; ++l) v[j].d[l] = Y(j, l);
    }
    const std::vector<S> values(values_.begin(), values_.end());
    evaluate(v.data(), values.data(), G.data(), J.data());
    std::vector<IntervalMatrix> dJ(Y.cols, IntervalMatrix(N, N));
    for (int l = 0; l < Y.cols; ++l)
      for (std::size_t e = 0; e < J.size(); ++e) dJ[l].a[e] = J[e].d[l];
    return dJ;
  }

 private:
  template <typename S>
  void evaluate(const S* V, const S* values, S* G, S* J) const {
    const NominalSolution& s = family_.start();
    const Robot& robot = family_.robot();
    if (robot.dof() == 3)
      assembleInverseKinematics<3, S>(robot, s.configuration.pose, family_.closure(), values,
                                      s.parameters.E, s.scaling, V, G, J);
    else
      assembleInverseKinematics<6, S>(robot, s.configuration.pose, family_.closure(), values,
                                      s.parameters.E, s.scaling, V, G, J);
  }
  const ClosureFamily& family_;
  std::vector<Interval> values_;
};

std::optional<FamilyEnclosure> proveFamily(const ClosureFamily& family,
                                           const std::vector<Interval>& values);

// Narrows the slope Y = dv/dc over V (scaled unknowns per closure unit) by its centred form,
// Y(c) in Y(c~) + Z (c - c~): the slope at the centre's member, proven at that point where the
// Krawczyk matrix is of rounding size, and its derivative Z along the family, G_v Z_kl =
// -G_vv[Y_k, Y_l] (the closure rows are linear in c), by the linear Krawczyk iteration over V.
// The slope over V alone is wide in the rows of small entries: there M's rows meet the large
// entries of the others (the rest lengths' slope of CoGiRo's family, a quarter wide on boxes of
// 0.04 N), where the centred form's width falls with the box.
void centreSlope(const ClosureFamily& family, const IntervalInverseKinematics& ik,
                 const std::vector<Interval>& values, const std::vector<double>& centre,
                 const IntervalVector& V, const IntervalMatrix& M, const Eigen::MatrixXd& P,
                 double lengthScale, IntervalMatrix& Y) {
  const int r = Y.cols, N = Y.rows;
  bool point = true;
  for (const Interval& c : values) point = point && c.isPoint();
  if (point || r > IntervalInverseKinematics::kDirections) return;
  std::vector<Interval> at;
  for (double c : centre) at.emplace_back(c);
  const auto member = proveFamily(family, at);
  if (!member) return;
  const std::vector<IntervalMatrix> dJ = ik.jacobianAlong(V, Y);
  IntervalMatrix PH(N, r * r);  // P G_vv[Y_k, Y_l], column k r + l
  for (int k = 0; k < r; ++k)
    for (int l = 0; l < r; ++l) {
      IntervalVector H(N, Interval(0.0));
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) H[i] += dJ[l](i, j) * Y(j, k);
      for (int i = 0; i < N; ++i) {
        Interval x(0.0);
        for (int j = 0; j < N; ++j) x += P(i, j) * H[j];
        PH(i, k * r + l) = x;
      }
    }
  const auto Z = linearKrawczyk(M, PH, -midpoint(PH));
  if (!Z) return;
  // The rows the enclosure keeps, the rest lengths' (the member's slope is in metres).
  const int n = N / 3;
  for (int k = 0; k < r; ++k)
    for (int i = 0; i < n; ++i) {
      Interval y = member->slope[k * n + i] / lengthScale;
      for (int l = 0; l < r; ++l) y += (*Z)(2 * n + i, k * r + l) * (values[l] - centre[l]);
      Y(2 * n + i, k) = intersect(Y(2 * n + i, k), y);
    }
}

std::optional<FamilyEnclosure> proveFamily(const ClosureFamily& family,
                                           const std::vector<Interval>& values) {
  const int r = family.size();
  std::vector<double> centre;
  for (const Interval& c : values) centre.push_back(c.mid());
  NominalSolution member;
  try {
    member = family.at(centre);
  } catch (const ModelError&) {
    return std::nullopt;
  }
  const Eigen::VectorXd vTilde = inverseKinematicsUnknowns(member);
  const int N = static_cast<int>(vTilde.size()), n = N / 3;
  const Scaling& scaling = member.scaling;

  // The point preconditioner and the point slope, from the double system at the member.
  std::vector<ClosureCondition> closure = family.closure();
  for (int k = 0; k < r; ++k) closure[family.entry(k)].value = centre[k];
  const InverseKinematicsSystem point(family.robot(), member.configuration.pose, closure,
                                      member.parameters.E, scaling);
  Eigen::VectorXd h;
  Eigen::MatrixXd J;
  point.linearize(vTilde, h, J);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
  if (!(lu.rcond() > 1e-15)) return std::nullopt;
  const Eigen::MatrixXd P = lu.inverse();
  // J dv/dc = dG: the closure rows read (q - c) / scale.
  Eigen::MatrixXd dG = Eigen::MatrixXd::Zero(N, r);
  std::vector<Interval> inverseScale(static_cast<std::size_t>(r));
  std::vector<int> row(static_cast<std::size_t>(r));
  for (int k = 0; k < r; ++k) {
    row[k] = family.closureRow(k);
    inverseScale[k] = Interval(1.0) / Interval(family.closureRowScale(k, scaling));
    dG(row[k], k) = inverseScale[k].mid();
  }
  const Eigen::MatrixXd slope = P * dG;

  const IntervalInverseKinematics ik(family, values);
  IntervalVector PG(N);
  {
    const IntervalVector G = ik.residual(pointBox(vTilde));
    for (int i = 0; i < N; ++i) {
      Interval s(0.0);
      for (int j = 0; j < N; ++j) s += P(i, j) * G[j];
      PG[i] = s;
    }
  }
  auto contraction = [&](const IntervalVector& V) {
    const IntervalMatrix JV = ik.jacobian(V);
    IntervalMatrix M(N, N);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        Interval s(i == j ? 1.0 : 0.0);
        for (int l = 0; l < N; ++l) s -= P(i, l) * JV(l, j);
        M(i, j) = s;
      }
    return M;
  };

  // First radius: the slope over half the box, with a margin and a floor; then epsilon-inflation.
  Eigen::VectorXd radius = Eigen::VectorXd::Zero(N);
  for (int k = 0; k < r; ++k) radius += slope.col(k).cwiseAbs() * (0.5 * values[k].width());
  radius *= 1.5;
  for (int j = 0; j < N; ++j) radius[j] = std::max(radius[j], 1e-12 * (1.0 + std::abs(vTilde[j])));
  constexpr int kInflations = 10;
  for (int attempt = 0; attempt < kInflations; ++attempt) {
    IntervalVector V(N);
    for (int j = 0; j < N; ++j) V[j] = Interval(vTilde[j] - radius[j], vTilde[j] + radius[j]);
    const IntervalMatrix M = contraction(V);
    IntervalVector K(N);
    bool inside = true;
    for (int i = 0; i < N; ++i) {
      Interval k = Interval(vTilde[i]) - PG[i];
      for (int j = 0; j < N; ++j) k += M(i, j) * (V[j] - vTilde[j]);
      K[i] = k;
      if (!V[i].containsInInterior(k)) inside = false;
    }
    if (!inside) {
      for (int j = 0; j < N; ++j) {
        const double reach = std::max(std::abs(K[j].lo - vTilde[j]), std::abs(K[j].hi - vTilde[j]));
        radius[j] = std::max(1.5 * radius[j], 1.1 * reach);
      }
      continue;
    }
    // The slope over V: J(v) Y = dG for every v in V, by the linear Krawczyk iteration.
    IntervalMatrix minusPdG(N, r);
    for (int k = 0; k < r; ++k)
      for (int i = 0; i < N; ++i) minusPdG(i, k) = -(P(i, row[k]) * inverseScale[k]);
    auto Y = linearKrawczyk(M, minusPdG, slope);
    if (!Y) return std::nullopt;
    centreSlope(family, ik, values, centre, V, M, P, scaling.length, *Y);
    FamilyEnclosure e;
    for (int i = 0; i < n; ++i)
      e.lengths.push_back(intersect(K[2 * n + i], V[2 * n + i]) * scaling.length);
    for (int k = 0; k < r; ++k)
      for (int i = 0; i < n; ++i) e.slope.push_back((*Y)(2 * n + i, k) * scaling.length);
    return e;
  }
  return std::nullopt;
}

std::optional<FamilyEnclosure> enclosePart(const ClosureFamily& family,
                                           const std::vector<Interval>& values, int splits) {
  if (auto e = proveFamily(family, values)) return e;
  if (splits == 0) return std::nullopt;
  std::size_t widest = 0;
  for (std::size_t k = 1; k < values.size(); ++k)
    if (values[k].width() > values[widest].width()) widest = k;
  std::vector<Interval> low = values, high = values;
  low[widest].hi = high[widest].lo = values[widest].mid();
  const auto a = enclosePart(family, low, splits - 1);
  if (!a) return std::nullopt;
  const auto b = enclosePart(family, high, splits - 1);
  if (!b) return std::nullopt;
  FamilyEnclosure both = *a;
  for (std::size_t i = 0; i < both.lengths.size(); ++i)
    both.lengths[i] = hull(a->lengths[i], b->lengths[i]);
  for (std::size_t i = 0; i < both.slope.size(); ++i)
    both.slope[i] = hull(a->slope[i], b->slope[i]);
  return both;
}

}  // namespace

std::optional<FamilyEnclosure> encloseFamily(const ClosureFamily& family,
                                             const std::vector<Interval>& values) {
  return enclosePart(family, values, kFamilySplits);
}

FamilyEnclosure familyOver(const ExtremaProblem& problem, const std::vector<Interval>& box) {
  const ClosureFamily* family = problem.box.family();
  if (!family) throw std::logic_error("the IK family of a box that has none");
  std::vector<Interval> values(static_cast<std::size_t>(family->size()));
  for (int j = 0; j < problem.box.size(); ++j)
    if (problem.box[j].kind == ParameterKind::IkClosure) values[problem.box[j].cable] = box[j];
  // A search asks for the same sides many times (every cell of one closure slice, each proof and
  // bound of a cell): the enclosures are kept per thread, by family and sides.
  constexpr std::size_t kKept = 4096;
  using Key = std::pair<std::uint64_t, std::vector<std::pair<double, double>>>;
  thread_local std::map<Key, std::optional<FamilyEnclosure>> kept;
  Key key{family->serial(), {}};
  for (const Interval& c : values) key.second.emplace_back(c.lo, c.hi);
  auto found = kept.find(key);
  if (found == kept.end()) {
    if (kept.size() >= kKept) kept.clear();
    found = kept.emplace(std::move(key), encloseFamily(*family, values)).first;
  }
  const std::optional<FamilyEnclosure>& e = found->second;
  if (!e) {
    std::string text = "no proof of the IK family over closure values";
    for (const Interval& c : values)
      text += " [" + messageNumber(c.lo) + ", " + messageNumber(c.hi) + "]";
    throw FamilyNotEnclosed(text);
  }
  return *e;
}

}  // namespace cdpr
