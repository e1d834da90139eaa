#include "certify/PoseStiffness.hpp"

#include <optional>
#include <stdexcept>

#include "certify/PreconditionedJacobian.hpp"
#include "model/CableTerms.hpp"
#include "model/SecondOrderJet.hpp"

namespace cdpr {

namespace {

template <int Dof>
using FirstOrder = Dual<Interval, Dof + 2>;
template <int Dof>
using SecondOrder = Dual<FirstOrder<Dof>, Dof + 2>;
// Second order along directions: the same derivatives, each mixed one stored once.
template <int Dof>
using AlongDirections = SecondOrderJet<Interval, Dof + 2>;

// The local variables (pose, then Fx, Fz) seeded at index k, to first and second order.
template <int Dof>
FirstOrder<Dof> firstOrderVariable(const Interval& x, int k) {
  return FirstOrder<Dof>::variable(x, k);
}
template <int Dof>
SecondOrder<Dof> secondOrderVariable(const Interval& x, int k) {
  SecondOrder<Dof> r(FirstOrder<Dof>::variable(x, k));
  r.d[k] = FirstOrder<Dof>(Interval(1.0));
  return r;
}

// A variable that moves along point rates, rates[a] per unit of direction a (m of them), to
// second order: its second derivatives vanish.
template <int Dof>
AlongDirections<Dof> alongRates(const Interval& x,
                                const Eigen::Ref<const Eigen::RowVectorXd>& rates) {
  AlongDirections<Dof> r(x);
  for (int a = 0; a < static_cast<int>(rates.size()); ++a) r.g[a] = Interval(rates[a]);
  return r;
}

template <int Dof, typename D, typename Seed>
PlatformPlacement<D> placementOf(const Robot& robot, const IntervalVector& X, Seed variable) {
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = variable(X[j], j);
  return placePlatform<Dof>(robot, pose);
}

// Cable i's terms with its end point at the winch: the residuals are then minus the end point's
// geometry.
template <int Dof, typename D, typename Seed>
CableTerms<Dof, D> geometryTerms(const Robot& robot, int i, const PlatformPlacement<D>& placement,
                                 const Interval& Fx, const Interval& Fz, Seed variable) {
  const CableEndPoint<D> origin{D(0.0), D(0.0)};
  return cableTermsAround<Dof, D>(robot, i, placement, variable(Fx, Dof), variable(Fz, Dof + 1),
                                  origin);
}

template <int Dof>
CableGeometry geometryOf(const Robot& robot, int i, const PlatformPlacement<FirstOrder<Dof>>& x,
                         const Interval& Fx, const Interval& Fz) {
  const auto t = geometryTerms<Dof>(robot, i, x, Fx, Fz, &firstOrderVariable<Dof>);
  CableGeometry g;
  g.end.h = -t.residualX.v;
  g.end.v = -t.residualZ.v;
  g.end.J = IntervalMatrix(2, Dof);
  g.wrenchX = IntervalMatrix(Dof, Dof);
  g.wrenchF = IntervalMatrix(Dof, 2);
  g.wrench.resize(Dof);
  for (int j = 0; j < Dof; ++j) {
    g.end.J(0, j) = -t.residualX.d[j];
    g.end.J(1, j) = -t.residualZ.d[j];
  }
  for (int k = 0; k < Dof; ++k) {
    g.wrench[k] = t.wrench[k].v;
    for (int j = 0; j < Dof; ++j) g.wrenchX(k, j) = t.wrench[k].d[j];
    g.wrenchF(k, 0) = t.wrench[k].d[Dof];
    g.wrenchF(k, 1) = t.wrench[k].d[Dof + 1];
  }
  return g;
}

// Cable i's end point (h, v) and its Jacobian in the pose, without the wrench.
template <int Dof>
CableEnd endOf(const Robot& robot, int i, const PlatformPlacement<FirstOrder<Dof>>& x) {
  const CableChord<FirstOrder<Dof>> c = cableChord<Dof>(robotMounting(robot, i), i, x);
  CableEnd e;
  e.h = c.horizontal.v;
  e.v = c.dz.v;
  e.J = IntervalMatrix(2, Dof);
  for (int j = 0; j < Dof; ++j) {
    e.J(0, j) = c.horizontal.d[j];
    e.J(1, j) = c.dz.d[j];
  }
  return e;
}

template <int Dof>
std::vector<IntervalMatrix> geometryHessiansOf(const Robot& robot, int i,
                                               const PlatformPlacement<SecondOrder<Dof>>& x,
                                               const Interval& Fx, const Interval& Fz) {
  constexpr int K = Dof + 2;
  const auto t = geometryTerms<Dof>(robot, i, x, Fx, Fz, &secondOrderVariable<Dof>);
  std::vector<IntervalMatrix> h(2 + Dof, IntervalMatrix(K, K));
  auto fill = [&](IntervalMatrix& m, const SecondOrder<Dof>& y, double sign) {
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) m(a, b) = sign * y.d[a].d[b];
  };
  fill(h[0], t.residualX, -1.0);
  fill(h[1], t.residualZ, -1.0);
  for (int k = 0; k < Dof; ++k) fill(h[2 + k], t.wrench[k], 1.0);
  return h;
}

template <int Dof>
std::vector<std::vector<Interval>> pairDerivativesOf(
    const Robot& robot, int i, const PlatformPlacement<AlongDirections<Dof>>& x, const Interval& Fx,
    const Interval& Fz, const Eigen::MatrixXd& forceRates) {
  const int m = static_cast<int>(forceRates.cols());
  auto forces = [&](const Interval& F, int k) {
    return alongRates<Dof>(F, forceRates.row(k - Dof));
  };
  const auto t = geometryTerms<Dof>(robot, i, x, Fx, Fz, forces);
  auto pairs = [&](const AlongDirections<Dof>& y, double sign) {
    std::vector<Interval> p;
    p.reserve(static_cast<std::size_t>(m) * (m + 1) / 2);
    for (int a = 0; a < m; ++a)
      for (int b = a; b < m; ++b) p.push_back(sign * y.h[AlongDirections<Dof>::pair(a, b)]);
    return p;
  };
  std::vector<std::vector<Interval>> r{pairs(t.residualX, -1.0), pairs(t.residualZ, -1.0)};
  for (int k = 0; k < Dof; ++k) r.push_back(pairs(t.wrench[k], 1.0));
  return r;
}

template <int Dof>
struct PlacementsOf {
  PlatformPlacement<FirstOrder<Dof>> first;
  std::optional<PlatformPlacement<SecondOrder<Dof>>> second;
  std::optional<PlatformPlacement<AlongDirections<Dof>>> along;
};

}  // namespace

struct PoseGeometry::Placements {
  const Robot& robot;
  std::optional<PlacementsOf<3>> planar;
  std::optional<PlacementsOf<6>> spatial;
  int directions = -1;  // m where the second-order placement moves along m directions
};

namespace {

template <int Dof>
PlacementsOf<Dof> placementsOf(const Robot& robot, const IntervalVector& X, bool withHessians) {
  PlacementsOf<Dof> p{
      placementOf<Dof, FirstOrder<Dof>>(robot, X, &firstOrderVariable<Dof>), {}, {}};
  if (withHessians)
    p.second = placementOf<Dof, SecondOrder<Dof>>(robot, X, &secondOrderVariable<Dof>);
  return p;
}

template <int Dof>
PlacementsOf<Dof> placementsAlong(const Robot& robot, const IntervalVector& X,
                                  const Eigen::MatrixXd& directions) {
  PlacementsOf<Dof> p = placementsOf<Dof>(robot, X, false);
  p.along = placementOf<Dof, AlongDirections<Dof>>(
      robot, X, [&](const Interval& x, int j) { return alongRates<Dof>(x, directions.row(j)); });
  return p;
}

}  // namespace

PoseGeometry::PoseGeometry(const Robot& robot, const IntervalVector& X,
                           const Eigen::MatrixXd& directions) {
  if (directions.cols() > maxDirections(robot.dof()))
    throw std::logic_error("PoseGeometry: more directions than its duals hold");
  auto p =
      std::make_shared<Placements>(Placements{robot, {}, {}, static_cast<int>(directions.cols())});
  if (robot.dof() == 3)
    p->planar = placementsAlong<3>(robot, X, directions);
  else
    p->spatial = placementsAlong<6>(robot, X, directions);
  placements_ = std::move(p);
}

PoseGeometry::PoseGeometry(const Robot& robot, const IntervalVector& X, bool withHessians) {
  auto p = std::make_shared<Placements>(Placements{robot, {}, {}});
  if (robot.dof() == 3)
    p->planar = placementsOf<3>(robot, X, withHessians);
  else
    p->spatial = placementsOf<6>(robot, X, withHessians);
  placements_ = std::move(p);
}

CableEnd PoseGeometry::end(int i) const {
  const Placements& p = *placements_;
  return p.planar ? endOf<3>(p.robot, i, p.planar->first) : endOf<6>(p.robot, i, p.spatial->first);
}

CableGeometry PoseGeometry::cable(int i, const Interval& Fx, const Interval& Fz) const {
  const Placements& p = *placements_;
  return p.planar ? geometryOf<3>(p.robot, i, p.planar->first, Fx, Fz)
                  : geometryOf<6>(p.robot, i, p.spatial->first, Fx, Fz);
}

std::vector<IntervalMatrix> PoseGeometry::hessians(int i, const Interval& Fx,
                                                   const Interval& Fz) const {
  const Placements& p = *placements_;
  if (p.planar ? !p.planar->second : !p.spatial->second)
    throw std::logic_error("PoseGeometry::hessians needs the placement's second derivatives");
  return p.planar ? geometryHessiansOf<3>(p.robot, i, *p.planar->second, Fx, Fz)
                  : geometryHessiansOf<6>(p.robot, i, *p.spatial->second, Fx, Fz);
}

std::vector<std::vector<Interval>> PoseGeometry::pairDerivatives(
    int i, const Interval& Fx, const Interval& Fz, const Eigen::MatrixXd& forceRates) const {
  const Placements& p = *placements_;
  if ((p.planar ? !p.planar->along : !p.spatial->along) || p.directions != forceRates.cols())
    throw std::logic_error(
        "PoseGeometry::pairDerivatives needs the placement along its directions");
  return p.planar ? pairDerivativesOf<3>(p.robot, i, *p.planar->along, Fx, Fz, forceRates)
                  : pairDerivativesOf<6>(p.robot, i, *p.spatial->along, Fx, Fz, forceRates);
}

RotatedCable rotatedCable(const Robot& robot, int i, const Interval& a, const Interval& n,
                          const Interval& L0, const Interval& kappa, const Eigen::Matrix2d& Q,
                          bool parameterRates, const Interval& direction) {
  RotatedCable c;
  if (!certainlyPositive(Q(0, 0) * a + Q(0, 1) * n)) return c;
  const double q[2][2] = {{Q(0, 0), Q(0, 1)}, {Q(1, 0), Q(1, 1)}};
  const double area = robot.cables[i].area();
  const RotatedGradient g =
      rotatedIrvineGradient(rotatedForceBox(a, n, q, direction), L0, kappa / area,
                            robot.weightPerLength(i), q, parameterRates);
  for (int p = 0; p < 2; ++p) {
    for (int m = 0; m < 2; ++m) c.D(p, m) = g[p][m];
    c.dL0[p] = g[p][2];
    c.dKappa[p] = g[p][3] / area;  // the axial compliance is kappa / A
  }
  // D = [[along, b], [b, d]]: with s = along - b^2 / d (the Schur complement),
  // K = [[1/s, -(b/d)/s], [-(b/d)/s, 1/d + (b/d)^2/s]].
  const Interval& along = c.D(0, 0);
  const Interval b = intersect(c.D(0, 1), c.D(1, 0));
  const Interval& d = c.D(1, 1);
  if (!certainlyPositive(d)) return c;
  const Interval ratio = b / d;
  const Interval s = along - b * ratio;
  if (!certainlyPositive(s)) return c;
  c.K(0, 0) = 1.0 / s;
  c.K(0, 1) = c.K(1, 0) = -(ratio / s);
  c.K(1, 1) = 1.0 / d + sqr(ratio) / s;
  c.valid = true;
  return c;
}

IntervalVector appliedWrenchOf(const Robot& robot) {
  if (robot.dof() == 3) {
    const auto w = appliedWrench<3>(robot);
    return IntervalVector(w.begin(), w.end());
  }
  const auto w = appliedWrench<6>(robot);
  return IntervalVector(w.begin(), w.end());
}

IntervalMatrix product(const IntervalMatrix& A, const IntervalMatrix& B) {
  IntervalMatrix P(A.rows, B.cols);
  for (int c = 0; c < B.cols; ++c)
    for (int k = 0; k < A.cols; ++k) {
      const Interval& b = B(k, c);
      if (exactlyZero(b)) continue;
      for (int r = 0; r < A.rows; ++r) P(r, c) += A(r, k) * b;
    }
  return P;
}

IntervalMatrix pointMatrix(const Eigen::MatrixXd& A) {
  IntervalMatrix M(static_cast<int>(A.rows()), static_cast<int>(A.cols()));
  for (int c = 0; c < M.cols; ++c)
    for (int r = 0; r < M.rows; ++r) M(r, c) = Interval(A(r, c));
  return M;
}

PoseStiffness poseStiffness(const std::vector<CableGeometry>& geometry,
                            const std::vector<RotatedCable>& cables,
                            const std::vector<Eigen::Matrix2d>& frames) {
  const int n = static_cast<int>(geometry.size());
  PoseStiffness s;
  for (int i = 0; i < n; ++i) {
    const CableGeometry& g = geometry[i];
    const RotatedCable& c = cables[i];
    const IntervalMatrix A = timesRight(g.wrenchF, frames[i]);  // wrenchF Q
    const IntervalMatrix QtJ = times(frames[i].transpose(), g.end.J);
    PoseStiffness::Cable kept;
    kept.index = i;
    kept.wrenchX = g.wrenchX;
    kept.wrenchFQ = A;
    kept.K = c.K;
    kept.QtJ = QtJ;
    for (int p = 0; p < 2; ++p) {
      kept.dL0[p] = c.dL0[p];
      kept.dKappa[p] = c.dKappa[p];
    }
    s.cables.push_back(std::move(kept));
  }
  return s;
}

IntervalMatrix PoseStiffness::Cable::stretchRates(IntervalMatrix z,
                                                  const Eigen::MatrixXd* directions) const {
  const int n = directions ? static_cast<int>(directions->rows()) / 2 : z.cols / 2;
  for (int p = 0; p < 2; ++p) {
    if (!directions) {
      z(p, index) -= dL0[p];
      z(p, n + index) -= dKappa[p];
      continue;
    }
    for (int a = 0; a < z.cols; ++a)
      z(p, a) -= dL0[p] * (*directions)(index, a) + dKappa[p] * (*directions)(n + index, a);
  }
  return product(K, z);
}

IntervalMatrix PoseStiffness::Cable::forceRates(const Eigen::MatrixXd& dX) const {
  return stretchRates(timesRight(QtJ, dX), nullptr);
}

IntervalMatrix PoseStiffness::Cable::forceRates(const IntervalMatrix& dX) const {
  return stretchRates(product(QtJ, dX), nullptr);
}

IntervalMatrix PoseStiffness::GX() const {
  const int dof = cables.front().QtJ.cols;
  return preconditionedGX(Eigen::MatrixXd::Identity(dof, dof));
}

IntervalMatrix PoseStiffness::preconditionedGX(const Eigen::MatrixXd& C) const {
  const int dof = cables.front().QtJ.cols;
  IntervalMatrix wrenchX(dof, dof), G(dof, dof);
  for (const Cable& c : cables) {
    for (std::size_t e = 0; e < wrenchX.a.size(); ++e) wrenchX.a[e] += c.wrenchX.a[e];
    const IntervalMatrix term = product(times(C, c.wrenchFQ), product(c.K, c.QtJ));
    for (std::size_t e = 0; e < G.a.size(); ++e) G.a[e] += term.a[e];
  }
  const IntervalMatrix own = times(C, wrenchX);
  for (std::size_t e = 0; e < G.a.size(); ++e) G.a[e] += own.a[e];
  return G;
}

IntervalMatrix PoseStiffness::preconditionedGp(const Eigen::MatrixXd& C) const {
  const int n = static_cast<int>(cables.size()), dof = cables.front().QtJ.cols;
  IntervalMatrix G(dof, 2 * n);
  for (const Cable& c : cables) {
    // The cable's own rates alone (the pose held).
    const IntervalMatrix own =
        product(times(C, c.wrenchFQ), c.forceRates(Eigen::MatrixXd::Zero(dof, 2 * n)));
    for (std::size_t e = 0; e < G.a.size(); ++e) G.a[e] += own.a[e];
  }
  return G;
}

IntervalMatrix PoseStiffness::alongTangent(const Eigen::MatrixXd& S,
                                           const Eigen::MatrixXd& directions) const {
  const int dof = static_cast<int>(S.rows());
  const Eigen::MatrixXd SM = S * directions;
  IntervalMatrix M(dof, static_cast<int>(directions.cols()));
  for (const Cable& c : cables) {
    const IntervalMatrix term =
        product(c.wrenchFQ, c.stretchRates(timesRight(c.QtJ, SM), &directions));
    const IntervalMatrix own = timesRight(c.wrenchX, SM);
    for (std::size_t e = 0; e < M.a.size(); ++e) M.a[e] += term.a[e] + own.a[e];
  }
  return M;
}

}  // namespace cdpr
