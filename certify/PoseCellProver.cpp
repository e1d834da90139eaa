#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "certify/BranchCurve.hpp"
#include "certify/HansenSengupta.hpp"
#include "certify/PoseCell.hpp"
#include "certify/PoseCellForms.hpp"
#include "certify/PoseStiffness.hpp"

namespace cdpr {

namespace {

constexpr int kGuessCornerBits = 4;

class PoseProver {
 public:
  PoseProver(const SquareSystem& system, const ParameterCell& cell, const Eigen::VectorXd& u)
      : system_(system),
        robot_(system.robot()),
        P_(cell.hull),
        n_(system.cableCount()),
        dof_(system.dof()),
        u_(u),
        mid_(cell.centre),
        M_(cell.directions),
        t_(cell.extents),
        tZero_(cell.extents.size(), Interval(0.0)),
        curved_(!cell.sliced && bendsTheBranch(cell.directions)) {
    c_.box = cell.hull;
    c_.coordinates = coordinatesOf(mid_);
    if (cell.sliced) hullOffsets_ = c_.offsets(P_);
    for (const Interval& E : P_.E) kappa_.push_back(1.0 / E);
    for (int a = 0; a < static_cast<int>(t_.size()); ++a) all_.push_back(a);
  }

  // Whether the cell's directions move both a length and a compliance (L0 rows, then kappa):
  // a cable's stretch kappa L0 T / A then bends the branch through its tension's rate times its
  // compliance's offset, and predicting the branch to second order pays. CoGiRo, E in
  // [0.8 E, E] with every L0 +-0.25 mm: 49 cells in 97 tries with the curve, 728 in 1455 on the
  // tangent. With lengths alone the branch bends little and the tangent's line, whose pairs the
  // jets seeded along it give narrower: every L0 +-2 mm, 485 cells in 807 tries on the tangent,
  // 731 in 1229 with the curve.
  static bool bendsTheBranch(const Eigen::MatrixXd& M) {
    const int n = static_cast<int>(M.rows()) / 2;
    return M.cols() > 0 && (M.topRows(n).array() != 0).any() &&
           (M.bottomRows(n).array() != 0).any();
  }

  std::optional<PoseCell> prove(TubeFailure* failure) {
    std::string why;
    if (centre(why)) {
      guess();
      if (contract(why)) return std::move(c_);
    }
    if (failure) {
      *failure = TubeFailure{};
      failure->reason = why;
      // A cell whose cables fail on the predicted branch alone is far too wide: its halves fail
      // too. It is halved twice at once, the first time along the side that turns the failed
      // cable's force most in its chord frame, where a test in that frame loses most (a
      // bisection along that side where the cable failed over the pose's remainder). CoGiRo,
      // every L0 +-2 mm, with the cables' rows solved one by one: 1764, 1282 and 1532 cells in
      // 3527, 2265 and 2439 tries halving once, twice and three times; before that, halving
      // three times along the widest sides alone 2289 cells in 3623 tries, along that side first
      // 2190 in 3521. Aramid +-0.5 mm, 4 sides, before both: 33 tries and 17 cells in two, 25 and
      // 19 halving twice, 47 and 39 three times.
      if (predictionFailed_) failure->widestHalvings = std::min(2, static_cast<int>(t_.size()));
      if (failedCable_ >= 0) failure->heaviestColumn = turningColumn(failedCable_);
      if (slackCable_ >= 0) {
        // As a tube reports it: the cable, and the corner of the cell where the tangent puts its
        // Fx lowest, for the caller to tell a slack cable from a cell too wide.
        const int i = slackCable_;
        const Eigen::RowVectorXd slope = c_.cables[i].Q.row(0) * alongCell_[i].S;
        Eigen::VectorXd corner(static_cast<int>(t_.size()));
        for (int a = 0; a < corner.size(); ++a) corner[a] = slope[a] > 0 ? t_[a].lo : t_[a].hi;
        failure->cable = i;
        failure->lowestCorner = parametersAtOffsets(mid_, M_ * corner);
      }
    }
    return std::nullopt;
  }

 private:
  // Every cable's second derivatives along the cell's predicted branch, for each pair of
  // directions a <= b: its residual's (2) and its wrench's at the prediction's forces (dof).
  struct PredictionForms {
    std::vector<IntervalVector> rho, wrench;
  };

  // The parameter coordinate (L0, then kappa: H_p's columns) along which cable i's force turns
  // most over the cell relative to its chord frame: n / a moves by (S1 - t0 S0) / a per unit.
  int turningColumn(int i) const {
    const PoseCell::Cable& c = c_.cables[i];
    const double t0 = c.A[1] / c.A[0];
    int best = -1;
    double most = 0;
    for (int k = 0; k < M_.rows(); ++k) {
      double reach = 0;
      for (int a = 0; a < M_.cols(); ++a) reach += std::abs(M_(k, a)) * t_[a].width();
      const double turn = std::abs(c.S(1, k) - t0 * c.S(0, k)) * reach;
      if (turn > most) {
        most = turn;
        best = k;
      }
    }
    return best;
  }

  // The centre's solution, tangent, frames and preconditioners, in doubles.
  bool centre(std::string& why) {
    const Configuration conf = system_.fromScaled(u_);
    c_.X = conf.pose;
    Eigen::VectorXd h;
    Eigen::MatrixXd J, Jp;
    system_.linearize(u_, mid_, h, J, &Jp);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(J);
    if (!(lu_.rcond() > 1e-15)) {
      why = "the Jacobian H_u is singular at the box's centre";
      return false;
    }
    toComplianceColumns(Jp, mid_);
    const Eigen::MatrixXd tangent = -lu_.solve(Jp);  // scaled unknowns per unit of (L0, kappa)
    c_.S.resize(dof_, 2 * n_);
    for (int j = 0; j < dof_; ++j) c_.S.row(j) = tangent.row(j) * system_.columnScale(j);
    St_ = c_.S * M_;
    const double Fs = system_.scaling().force;
    atCentre_.emplace(robot_, pointBox(c_.X));
    std::vector<CableGeometry> geometry;
    std::vector<RotatedCable> rotated;
    for (int i = 0; i < n_; ++i) {
      PoseCell::Cable cable;
      const Eigen::Vector2d F = conf.forces.row(i).transpose();
      cable.Q = chordFrame(F, robot_.weightPerLength(i), mid_.L0[i]);
      cable.A = cable.Q.transpose() * F;
      cable.S = cable.Q.transpose() * tangent.middleRows(dof_ + 2 * i, 2) * Fs;
      const auto Fc = axisForces(cable.Q, {Interval(cable.A[0]), Interval(cable.A[1])});
      geometry.push_back(atCentre_->cable(i, Fc[0], Fc[1]));
      rotated.push_back(rotatedCable(robot_, i, cable.A[0], cable.A[1], mid_.L0[i],
                                     centreCompliance(P_, c_.coordinates, i), cable.Q));
      if (!rotated.back().valid) {
        why = "the flexibility of cable " + std::to_string(i + 1) + " is not proven positive";
        return false;
      }
      cableC_.push_back(Eigen::Matrix2d(midpoint(rotated.back().D)).inverse());
      frames_.push_back(cable.Q);
      c_.cables.push_back(std::move(cable));
    }
    const PoseStiffness s = poseStiffness(geometry, rotated, frames_);
    atCentreCables_ = rotated;
    const Eigen::PartialPivLU<Eigen::MatrixXd> g(midpoint(s.GX()));
    if (!(g.rcond() > 1e-15)) {
      why = "the robot's stiffness is singular at the box's centre";
      return false;
    }
    c_.C = g.inverse();
    firstOrder_ = times(c_.C, s.alongTangent(c_.S, M_));
    for (int i = 0; i < n_; ++i) {
      PoseCell::Cable& cable = c_.cables[i];
      cable.T = midpoint(product(s.cables[i].K, s.cables[i].QtJ));
      alongCell_.push_back(cable);
      alongCell_.back().S = cable.S * M_;
    }
    if (curved_) curveAtCentre(tangent);
    return true;
  }

  // The branch's second derivatives at the centre along every pair of the cell's directions
  // (branchSecondDerivatives), so that the cell predicts it to second order and its remainders
  // hold the third order alone: a guess the proof decides, as the tangent is. The branch bends
  // most where a stiff cable's modulus and length both vary: its stretch kappa L0 T / A moves
  // with its compliance's offset times its tension's rate.
  void curveAtCentre(const Eigen::MatrixXd& tangent) {
    const Eigen::MatrixXd bent =
        branchSecondDerivatives(system_, u_, mid_, M_, t_, tangent * M_, lu_);
    Eigen::MatrixXd Xpp(dof_, bent.cols());
    for (int j = 0; j < dof_; ++j) Xpp.row(j) = bent.row(j) * system_.columnScale(j);
    curveAlongCell_ = {all_, Xpp};
    std::vector<int> coordinates;  // an axis cell's direction a is the unit vector of one of them
    for (int a : all_) {
      Eigen::Index k;
      M_.col(a).cwiseAbs().maxCoeff(&k);
      coordinates.push_back(static_cast<int>(k));
    }
    c_.curve = {coordinates, Xpp};
    const double Fs = system_.scaling().force;
    for (int i = 0; i < n_; ++i) {
      const Eigen::MatrixXd Fpp =
          c_.cables[i].Q.transpose() * bent.middleRows(dof_ + 2 * i, 2) * Fs;
      c_.cables[i].curve = {coordinates, Fpp};
      cableCurves_.push_back({all_, Fpp});
      curveOverCell_.push_back(cableCurves_.back().over(t_));
    }
  }

  // First remainders: twice the Newton correction of the tangent's prediction at the corners
  // (a guess: the proof decides). Sixteen corners: a failed test grows the remainder its own
  // linear model predicts, so more corners only cost their residuals (256 of them were a tenth
  // of a cell's time; CoGiRo +-2 mm in 7.6 s with 16 against 8.8 s with 256, one cell more).
  void guess() {
    const double Fs = system_.scaling().force;
    Eigen::VectorXd poseReach = Eigen::VectorXd::Zero(dof_);
    std::vector<Eigen::Vector2d> cableReach(n_, Eigen::Vector2d::Zero());
    for (const Eigen::VectorXd& corner : remainderGuessCorners(t_, kGuessCornerBits)) {
      const CableParameters q = parametersAtOffsets(mid_, M_ * corner);
      const Eigen::VectorXd predicted = c_.predict(system_, q);
      Eigen::VectorXd r;
      system_.residual(predicted, q, r);
      const Eigen::VectorXd step = lu_.solve(r);
      Eigen::VectorXd dX(dof_);
      for (int j = 0; j < dof_; ++j) dX[j] = step[j] * system_.columnScale(j);
      poseReach = poseReach.cwiseMax(dX.cwiseAbs());
      for (int i = 0; i < n_; ++i) {
        const Eigen::Vector2d dF = step.segment(dof_ + 2 * i, 2) * Fs;
        const PoseCell::Cable& c = c_.cables[i];
        cableReach[i] = cableReach[i].cwiseMax((c.Q.transpose() * dF - c.T * dX).cwiseAbs());
      }
    }
    c_.W.resize(dof_);
    for (int j = 0; j < dof_; ++j)
      c_.W[j] = symmetric(2 * poseReach[j] + 1e-13 * (1 + std::abs(c_.X[j])));
    remainders_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      const double scale = 1e-12 * (1 + c_.cables[i].A.norm());
      remainders_[i] = {symmetric(2 * cableReach[i][0] + scale),
                        symmetric(2 * cableReach[i][1] + scale)};
    }
  }

  // The parameter offsets a cable test covers: the whole cell, or its centre alone.
  enum class Span { Cell, Centre };

  // Cable i's rotated forces over the span, for every pose remainder in w and force remainder in
  // y: along the cell's directions, and where the cell is a slice of its hull, also over the
  // hull's box (each encloses the same forces: their intersection does too).
  std::array<Interval, 2> cellForces(int i, Span span, const IntervalVector& w,
                                     const IntervalVector& y) const {
    if (span == Span::Centre) return rotatedForces(alongCell_[i], tZero_, w, y);
    auto an = rotatedForces(alongCell_[i], t_, w, withCurve(i, y));
    if (!hullOffsets_.empty()) {
      const auto overHull = rotatedForces(c_.cables[i], hullOffsets_, w, y);
      for (int p = 0; p < 2; ++p) an[p] = intersect(an[p], overHull[p]);
    }
    return an;
  }
  // A cable's force remainder y with its curve's range over the cell added: the curve is kept
  // apart from the cell's cables (alongCell_) and its range formed once.
  IntervalVector withCurve(int i, const IntervalVector& y) const {
    if (!curved_) return y;
    IntervalVector r = y;
    addTo(r, curveOverCell_[i]);
    return r;
  }
  // Cable i's force direction n / a over the same forces, a their along-chord hull.
  Interval cellDirection(int i, Span span, const IntervalVector& w, const IntervalVector& y,
                         const Interval& a) const {
    if (span == Span::Centre) return rotatedForceDirection(alongCell_[i], tZero_, w, y, a);
    Interval t = rotatedForceDirection(alongCell_[i], t_, w, withCurve(i, y), a);
    if (!hullOffsets_.empty())
      t = intersect(t, rotatedForceDirection(c_.cables[i], hullOffsets_, w, y, a));
    return t;
  }
  // Cable i's flexibility D and stiffness K (no parameter rates) over its forces `an` of the
  // span, their direction enclosed from the forces' affine form as well as from their hull.
  RotatedCable cellCable(int i, Span span, const IntervalVector& w, const IntervalVector& y,
                         const std::array<Interval, 2>& an) const {
    return rotatedCable(robot_, i, an[0], an[1], P_.L0[i], kappa_[i], frames_[i], false,
                        cellDirection(i, span, w, y, an[0]));
  }
  // The branch's predicted poses over the cell, X~ + S (p - p~) + X''(p - p~), in the same two
  // ways (a slice has no curve).
  IntervalVector cellPredictedPoses() const {
    IntervalVector X = affine(c_.X, St_, t_);
    if (curved_) addTo(X, curveAlongCell_.over(t_));
    if (!hullOffsets_.empty()) {
      const IntervalVector overHull = affine(c_.X, c_.S, hullOffsets_);
      for (int j = 0; j < dof_; ++j) X[j] = intersect(X[j], overHull[j]);
    }
    return X;
  }

  // A cable's test: its image K of the remainder, the part of it that does not depend on the
  // remainder, and the linear model of K's magnitudes a failed test grows the remainder by.
  struct Image {
    IntervalVector K, fixed;
    Eigen::MatrixXd model;
  };

  // The cable's test on its rotated remainder R, for every offset of the span and every
  // pose remainder in w, the cable's end point over the poses in `g`. Returns the image, or
  // nullopt.
  std::optional<Image> cableTest(int i, Span span, const IntervalVector& w, const CableEnd& g,
                                 const IntervalVector& R) const {
    const PoseCell::Cable& c = c_.cables[i];
    const auto an = cellForces(i, span, w, R);
    const RotatedCable rc = cellCable(i, span, w, R, an);
    if (!rc.valid) return std::nullopt;
    IntervalVector r = residualOnPrediction(i, span);
    const IntervalMatrix QtJ = times(c.Q.transpose(), g.J);
    const IntervalMatrix& D = rc.D;
    // In w by the slope D T - Q^T J over the hull.
    const IntervalMatrix Mw = product(D, pointMatrix(c.T));
    for (int p = 0; p < 2; ++p)
      for (int k = 0; k < dof_; ++k) r[p] += (Mw(p, k) - QtJ(p, k)) * w[k];
    Image image{IntervalVector(2), preconditioned(i, r), Eigen::MatrixXd()};
    const Eigen::Matrix2d& C = cableC_[i];
    IntervalMatrix A(2, 2);  // C D over the forces
    for (int p = 0; p < 2; ++p)
      for (int m = 0; m < 2; ++m) A(p, m) = C(p, 0) * D(0, m) + C(p, 1) * D(1, m);
    // Solved row by row, the across-chord row first (solvedRowByRow): the across-chord
    // flexibility follows the tension, which ranges over +-30 % on CoGiRo's cells, so that a
    // Krawczyk image takes (1 - A11) R1 of up to 0.5 R1, and the along-chord image takes y1 times
    // A01 of 10 to 20, which the across row's quotient and the y1 it proves keep smaller.
    // Uniqueness is the cable's monotonicity. Without A00, A11 > 0: the Krawczyk image, the
    // along-chord row over the across one likewise.
    if (auto K = solvedRowByRow(A, image.fixed, R, {1, 0})) {
      image.K = std::move(*K);
      image.model = comparisonMatrix(A);
    } else {
      const IntervalMatrix E = identityMinus(A);
      const Interval across = image.fixed[1] + E(1, 0) * R[0] + E(1, 1) * R[1];
      const bool meets = across.lo <= R[1].hi && R[1].lo <= across.hi;
      image.K[1] = across;
      image.K[0] =
          image.fixed[0] + E(0, 0) * R[0] + E(0, 1) * (meets ? intersect(across, R[1]) : R[1]);
      image.model = krawczykModel(E);
    }
    return image;
  }

  // rho = Q^T (e(F; L0, E A) - (h, v)(X)) at the centre, then its centred form in d along the
  // slice's centre line, to second order (its forms made once per cell): the pose's remainder
  // w = 0.
  IntervalVector residualOnPrediction(int i, Span span) const {
    IntervalVector r = centreResidual_[i];
    if (span == Span::Cell)
      for (int p = 0; p < 2; ++p) {
        for (int a : all_) r[p] += centreSlope_[i](p, a) * t_[a];
        r[p] += secondOrder_[i][p];
      }
    return r;
  }
  // -C r, the cable's preconditioned residual: the part of its image that its remainder does not
  // move.
  IntervalVector preconditioned(int i, const IntervalVector& r) const {
    const Eigen::Matrix2d& C = cableC_[i];
    return {-(C(0, 0) * r[0] + C(0, 1) * r[1]), -(C(1, 0) * r[0] + C(1, 1) * r[1])};
  }

  // rho's slope along the tangent, D S' - Q^T J S + the cable's own rates (2 x 2n).
  IntervalMatrix tangentSlope(int i, const RotatedCable& rc, const CableEnd& g) const {
    const PoseCell::Cable& c = c_.cables[i];
    const IntervalMatrix& D = rc.D;
    IntervalMatrix M = product(D, pointMatrix(c.S));
    const IntervalMatrix QtJS = timesRight(times(c.Q.transpose(), g.J), c_.S);
    for (int p = 0; p < 2; ++p) {
      for (int k = 0; k < 2 * n_; ++k) M(p, k) -= QtJS(p, k);
      M(p, i) += rc.dL0[p];
      M(p, n_ + i) += rc.dKappa[p];
    }
    return M;
  }

  // Every cable's residual on the cell's predicted branch (w = 0) to second order in d, once per
  // cell: rho(A + S' d + F''(d), X~ + S d + X''(d), p~ + d) in rho~ + rho_d(p~) d +
  // 1/2 sum_kl rho''_kl d_k d_l, the second derivatives over the prediction's hull (no remainder
  // in it). The first-order form over the hull instead multiplies the slope's width, which the
  // large force rates of a stiff cable make wide, by d. Along the curve the second derivatives
  // vanish at the centre, so that what stays of them is their change over the cell.
  bool prepareCableForms(std::string& why) {
    const IntervalVector noPose(dof_, Interval(0.0)), noRemainder(2, Interval(0.0));
    const bool seeded =
        !curved_ && all_.size() <= static_cast<std::size_t>(PoseGeometry::maxDirections(dof_));
    if (seeded)
      alongPrediction_.emplace(robot_, cellPredictedPoses(), St_);
    else
      alongPrediction_.emplace(robot_, cellPredictedPoses(), true);
    const IntervalMatrix poseDirections = predictedDirections(St_, curveAlongCell_);
    for (int i = 0; i < n_; ++i) {
      const PoseCell::Cable& c = c_.cables[i];
      const PoseCell::Cable& along = alongCell_[i];
      const auto F0 = axisForces(c.Q, rotatedForces(along, tZero_, noPose, noRemainder));
      const RotatedCable& rc0 = atCentreCables_[i];
      const CableEnd g0 = atCentre_->end(i);
      centreSlope_.push_back(timesRight(tangentSlope(i, rc0, g0), M_));
      const Interval EA = robot_.cables[i].area() / centreCompliance(P_, c_.coordinates, i);
      const CableEndPoint<Interval> e = cableEndPoint(F0[0], F0[1], Interval(mid_.L0[i]), EA,
                                                      Interval(robot_.weightPerLength(i)));
      const Interval ex = e.x - g0.h, ez = e.z - g0.v;
      centreResidual_.push_back(inChordFrame(c.Q, ex, ez));
      const auto an = cellForces(i, Span::Cell, noPose, noRemainder);
      const Interval direction = cellDirection(i, Span::Cell, noPose, noRemainder, an[0]);
      std::optional<ElasticStretch> stretch;
      if (curved_) stretch = elasticStretch(i);
      std::optional<PredictionForms> forms;
      if (seeded) {
        const RotatedHessians He =
            hessiansInCompliance(robot_, i, an, P_.L0[i], kappa_[i], c.Q, direction);
        const auto F = axisForces(c.Q, an);
        // The wrench's second derivatives take the forces' point rates too, Q S' (2 x m).
        forms = pairsOf(i, He, alongPrediction_->pairDerivatives(i, F[0], F[1], c.Q * along.S),
                        pointMatrix(along.S));
      } else {
        forms = pairForms(i, an, direction, poseDirections, stretch);
      }
      if (!forms) {
        why = "the flexibility of cable " + std::to_string(i + 1) +
              " is not proven positive on the cell's predicted branch";
        return false;
      }
      const PredictionForms& f = *forms;
      secondOrder_.push_back(quadraticForm(
          all_, t_, 2, [&](std::size_t a, std::size_t b) { return f.rho[pairIndex(a, b)]; }));
      beyondSecondOrder_.push_back(stretch ? stretch->beyondSecondOrder(t_)
                                           : IntervalVector(2, Interval(0.0)));
      addTo(secondOrder_.back(), beyondSecondOrder_.back());
      predictionForms_.push_back(std::move(*forms));
    }
    return true;
  }

  // The prediction's rates along the cell's directions over the cell, S + the curve's gradient
  // (its column a is S_a + sum_b V_ab t_b): S itself without a curve.
  IntervalMatrix predictedDirections(const Eigen::MatrixXd& S, const PairForm& curve) const {
    IntervalMatrix d = pointMatrix(S);
    if (curve.empty()) return d;
    const std::size_t m = all_.size();
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b) {
        const int column = static_cast<int>(pairColumn(std::min(a, b), std::max(a, b), m));
        for (int r = 0; r < S.rows(); ++r) d(r, static_cast<int>(a)) += curve.V(r, column) * t_[b];
      }
    return d;
  }

  // Cable i's second derivatives along every pair of the cell's directions over the predicted
  // poses (alongPrediction_, made with Hessians) and its rotated forces an there: its residual's
  // and its wrench's, the pose moving along dX and the forces along the prediction's rates over
  // the cell (predictedDirections). Along the cell's curve (a stretch given) each pair also takes
  // the first-order terms of the curve's own second derivatives: rho_F F''_ab + rho_X X''_ab =
  // D F''_ab - Q^T J X''_ab, and the wrench's wrench_X X''_ab + wrench_F Q F''_ab. nullopt where
  // the cable's flexibility is not proven positive.
  std::optional<PredictionForms> pairForms(int i, const std::array<Interval, 2>& an,
                                           const Interval& direction, const IntervalMatrix& dX,
                                           const std::optional<ElasticStretch>& stretch) const {
    const Eigen::Matrix2d& Q = frames_[i];
    const Interval& L0 = P_.L0[i];
    const PoseGeometry& poses = *alongPrediction_;
    const auto F = axisForces(Q, an);
    const std::vector<IntervalMatrix> Hg = poses.hessians(i, F[0], F[1]);
    const IntervalMatrix dF =
        predictedDirections(alongCell_[i].S, stretch ? cableCurves_[i] : PairForm{});
    const IntervalMatrix rates = times(Q, dF), none(2, 0);
    std::vector<std::vector<Interval>> geometry{pairSecondDerivatives(Hg[0], dX, none),
                                                pairSecondDerivatives(Hg[1], dX, none)};
    for (int o = 0; o < dof_; ++o) geometry.push_back(pairSecondDerivatives(Hg[2 + o], dX, rates));
    if (!stretch)
      return pairsOf(i, hessiansInCompliance(robot_, i, an, L0, kappa_[i], Q, direction), geometry,
                     dF);
    // Along the curve the cable's elastic stretch, a polynomial in the offsets, is taken exactly
    // (elasticStretch): the Hessians and flexibility here are the inextensible catenary's
    // (a compliance of 0, and no second derivative in it).
    RotatedHessians He = hessiansInCompliance(robot_, i, an, L0, Interval(0.0), Q, direction);
    for (auto& row : He)
      for (int m = 0; m < 4; ++m) row[m][3] = row[3][m] = Interval(0.0);
    PredictionForms forms = pairsOf(i, He, geometry, dF);
    if (!certainlyPositive(F[0])) return std::nullopt;
    const IntervalMatrix D =
        rotatedCable(robot_, i, an[0], an[1], L0, Interval(0.0), Q, false, direction).D;
    const CableGeometry g = poses.cable(i, F[0], F[1]);
    const IntervalMatrix QtJ = times(Q.transpose(), g.end.J);
    const IntervalMatrix wFQ = product(g.wrenchF, pointMatrix(Q));
    const Eigen::MatrixXd& Xpp = curveAlongCell_.V;
    const Eigen::MatrixXd& Fpp = cableCurves_[i].V;
    const std::vector<IntervalVector> elastic = stretch->pairs();
    for (std::size_t ab = 0; ab < forms.rho.size(); ++ab) {
      const int col = static_cast<int>(ab);
      for (int p = 0; p < 2; ++p) {
        Interval r = D(p, 0) * Fpp(0, col) + D(p, 1) * Fpp(1, col) + elastic[ab][p];
        for (int k = 0; k < dof_; ++k) r -= QtJ(p, k) * Xpp(k, col);
        forms.rho[ab][p] += r;
      }
      for (int o = 0; o < dof_; ++o) {
        Interval w = wFQ(o, 0) * Fpp(0, col) + wFQ(o, 1) * Fpp(1, col);
        for (int k = 0; k < dof_; ++k) w += g.wrenchX(o, k) * Xpp(k, col);
        forms.wrench[ab][o] += w;
      }
    }
    return forms;
  }

  // Cable i's elastic stretch along the curve (ElasticStretch), taken exactly: through the
  // Hessians' hull its compliance offset times its tension's curve met the curve's slopes over
  // the cell twice (in the cross Hessian of compliance and force and in the flexibility's width)
  // and took most of the cable's remainder on CoGiRo's moduli and lengths.
  ElasticStretch elasticStretch(int i) const {
    const PoseCell::Cable& c = alongCell_[i];
    return {centreCompliance(P_, c_.coordinates, i),
            Interval(mid_.L0[i]),
            robot_.cables[i].area(),
            robot_.weightPerLength(i),
            M_.row(n_ + i).transpose(),
            M_.row(i).transpose(),
            axisForces(c.Q, {Interval(c.A[0]), Interval(c.A[1])}),
            c.Q * c.S,
            {all_, c.Q * cableCurves_[i].V},
            frames_[i]};
  }

  // Cable i's pairs from its rotated Hessians He and the pairs of its end point's and wrench's
  // `geometry` (h, v, then the wrench's components), its rotated forces moving along dF.
  PredictionForms pairsOf(int i, const RotatedHessians& He,
                          const std::vector<std::vector<Interval>>& geometry,
                          const IntervalMatrix& dF) const {
    auto direction = [&](int a) {
      return std::array<Interval, 4>{dF(0, a), dF(1, a), Interval(M_(i, a)),
                                     Interval(M_(n_ + i, a))};
    };
    const std::vector<Interval>& h = geometry[0];
    const std::vector<Interval>& v = geometry[1];
    PredictionForms forms;
    for (std::size_t a = 0; a < all_.size(); ++a)
      for (std::size_t b = a; b < all_.size(); ++b) {
        const std::size_t ab = pairIndex(a, b);
        const auto rho = residualSecondDerivative(He, {h[ab], v[ab]}, frames_[i],
                                                  direction(all_[a]), direction(all_[b]));
        forms.rho.push_back({rho[0], rho[1]});
        IntervalVector w2(dof_);
        for (int o = 0; o < dof_; ++o) w2[o] = geometry[2 + o][ab];
        forms.wrench.push_back(std::move(w2));
      }
    return forms;
  }

  // The pairs a <= b of the cell's directions, in the order prepareCableForms stores them.
  std::size_t pairIndex(std::size_t a, std::size_t b) const {
    return pairColumn(a, b, all_.size());
  }

  // Every cable's test, inflating its remainder a few times; the enclosures in Y.
  bool provesCables(Span span, const IntervalVector& w, const PoseGeometry& poses,
                    std::vector<IntervalVector>& R, std::vector<IntervalVector>& Y,
                    std::string& why) {
    constexpr int kInflations = 4;
    Y.assign(n_, IntervalVector());
    const bool onLine =
        std::all_of(w.begin(), w.end(), [](const Interval& x) { return exactlyZero(x); });
    for (int i = 0; i < n_; ++i) {
      const CableEnd end = poses.end(i);
      // Without a pose remainder the image's fixed part is known before any test (the corners'
      // guess failed its first test for all but 45 of 57 358 cables on CoGiRo's +-2 mm cover).
      if (onLine) R[i] = holdingFixed(R[i], preconditioned(i, residualOnPrediction(i, span)));
      for (int attempt = 0; attempt < kInflations && Y[i].empty(); ++attempt) {
        const std::optional<Image> image = cableTest(i, span, w, end, R[i]);
        if (!image) break;
        if (insideInterior(image->K, R[i]))
          Y[i] = image->K;
        else
          R[i] = inflatedByModel(image->K, R[i], image->fixed, image->model);
      }
      if (Y[i].empty()) {
        // Slack where the slice's forces without the cable's own remainder reach Fx <= 0: a
        // remainder grown by a failed test's model says nothing of the cable.
        const IntervalVector none(2, Interval(0.0));
        const auto F = axisForces(c_.cables[i].Q, cellForces(i, span, w, none));
        const bool pulls = certainlyPositive(F[0]);
        if (!pulls) slackCable_ = i;
        failedCable_ = i;
        why = "the forces of cable " + std::to_string(i + 1) +
              (pulls ? " are not proven on the box (it is too wide)"
                     : " reach Fx <= 0 on the box's slice");
        return false;
      }
    }
    return true;
  }

  // The second-order term of the equilibrium along the cell's prediction, g(d) = G(X~ + S d +
  // X''(d), p~ + d) (the tangent's line where the cell has no curve), over the slice. There each
  // cable's forces are F~ + F' d + F''(d) + Q y (F' its rates at the centre, y in Yt its proven
  // remainder there), and y = -K rho(d): rho the cable's residual at the predicted forces, K its
  // stiffness between those forces and the solution's. The wrench is linear in the forces, so
  //   g(d) - g(0) - g'(0) d in 1/2 sum_kl (w''_kl - sum_i w_F Q K rho''_kl) d_k d_l
  //                             - sum_i w_F Q K (rho(0) + rho'(0) d),
  // the cables' terms summed before they meet d_k d_l: they cancel (the equilibrium bends little
  // where each cable's forces bend a lot), the product of an interval of either sign with
  // d_k d_l would not. No force rate over the cell enters: in a chord frame fixed over the cell
  // it meets the chord's turning times the along-chord stiffness, and the cables' Hessians then
  // meet those rates' widths (CoGiRo, every L0 +-2 mm, the central 40 %: 2.8 to 5.7 N on each
  // component of the wrench that way, 0.9 to 2.3 N this way). Returned preconditioned: each
  // pair's term is multiplied by C before it meets d_k d_l, so that the components of one term,
  // which vary together, are combined before they become an interval of either sign; C times the
  // sum's box combines components that vary independently. For the same reason a cable's
  // residual terms take C w_F Q before they meet its stiffness K, cable by cable. The pair terms
  // are large with a modulus and a length on every cable (a cable's stretch changes with its
  // compliance's offset times its tension's rate along the other offset). Cells / tries of
  // CoGiRo, E in [0.95 E, E] and L0 +-1 mm: 593 / 1185 before, 193 / 385 with C on each pair,
  // 157 / 313 with C w_F Q too; every L0 +-2 mm alone: 963 / 1763, 890 / 1617, 701 / 1239.
  std::optional<IntervalVector> curvature(const std::vector<IntervalVector>& Yt) const {
    const std::size_t pairs = predictionForms_.empty() ? 0 : predictionForms_[0].rho.size();
    // The wrench's own terms, summed over the cables and then preconditioned; the cables'
    // residual terms preconditioned cable by cable, C w_F Q K.
    std::vector<IntervalVector> wrench(pairs, IntervalVector(dof_, Interval(0.0)));
    std::vector<IntervalVector> pair(pairs, IntervalVector(dof_, Interval(0.0)));
    const IntervalVector noPose(dof_, Interval(0.0));
    IntervalVector total(dof_, Interval(0.0));
    for (int i = 0; i < n_; ++i) {
      const Eigen::Matrix2d& Q = frames_[i];
      const auto an = cellForces(i, Span::Cell, noPose, Yt[i]);
      const RotatedCable rc = cellCable(i, Span::Cell, noPose, Yt[i], an);
      if (!rc.valid) return std::nullopt;
      const auto F = axisForces(Q, an);
      const CableGeometry g = alongPrediction_->cable(i, F[0], F[1]);
      // C w_F Q K: the preconditioned wrench per unit of the cable's residual (dof x 2).
      const IntervalMatrix CWK = product(times(c_.C, product(g.wrenchF, pointMatrix(Q))), rc.K);
      IntervalVector rho = centreResidual_[i];
      addTo(rho, beyondSecondOrder_[i]);
      for (int p = 0; p < 2; ++p)
        for (int a : all_) rho[p] += centreSlope_[i](p, a) * t_[a];
      for (int o = 0; o < dof_; ++o) total[o] -= CWK(o, 0) * rho[0] + CWK(o, 1) * rho[1];
      const PredictionForms& forms = predictionForms_[i];
      for (std::size_t ab = 0; ab < pairs; ++ab)
        for (int o = 0; o < dof_; ++o) {
          wrench[ab][o] += forms.wrench[ab][o];
          pair[ab][o] -= CWK(o, 0) * forms.rho[ab][0] + CWK(o, 1) * forms.rho[ab][1];
        }
    }
    for (std::size_t ab = 0; ab < pairs; ++ab) addTimes(pair[ab], c_.C, wrench[ab]);
    const IntervalVector q = quadraticForm(
        all_, t_, dof_, [&](std::size_t a, std::size_t b) { return pair[pairIndex(a, b)]; });
    for (int o = 0; o < dof_; ++o) total[o] += q[o];
    return total;
  }

  // The equilibrium at the centre, with the forces that solve the cables there.
  bool centreEquilibrium(IntervalVector& G0, std::string& why) {
    const IntervalVector noPose(dof_, Interval(0.0));
    std::vector<IntervalVector> R0(n_), Y0;
    for (int i = 0; i < n_; ++i) {
      const double r = 1e-9 * (1 + c_.cables[i].A.norm());
      R0[i] = {symmetric(r), symmetric(r)};
    }
    if (!provesCables(Span::Centre, noPose, *atCentre_, R0, Y0, why)) return false;
    G0 = appliedWrenchOf(robot_);
    for (int i = 0; i < n_; ++i) {
      const auto F0 = axisForces(frames_[i], rotatedForces(alongCell_[i], tZero_, noPose, Y0[i]));
      const CableGeometry g0 = atCentre_->cable(i, F0[0], F0[1]);
      for (int k = 0; k < dof_; ++k) G0[k] += g0.wrench[k];
    }
    return true;
  }

  // The pose's Krawczyk test, inflating the remainder while it does not prove.
  bool contract(std::string& why) {
    constexpr int kInflations = 4;
    const IntervalVector noPose(dof_, Interval(0.0));
    if (!prepareCableForms(why)) return false;
    // The curvature is needed on the prediction only (the tangent's segments X~ + t S d, or the
    // curve), where the pose has no remainder: its own cable proofs there, once, so that it does
    // not grow with W.
    std::vector<IntervalVector> predictionRemainders = remainders_, Yt;
    if (!provesCables(Span::Cell, noPose, *alongPrediction_, predictionRemainders, Yt, why)) {
      predictionFailed_ = true;
      return false;
    }
    // The cables' tests over the pose's remainder start from what the prediction proved (their
    // first remainder, the corners' guess, failed for 92 % of the cables).
    for (int i = 0; i < n_; ++i) remainders_[i] = atLeastAround(remainders_[i], Yt[i]);
    const std::optional<IntervalVector> curved = curvature(Yt);  // C times it
    if (!curved) {
      why = "the flexibility of a cable is not proven positive on the cell's predicted branch";
      return false;
    }
    IntervalVector G0;
    if (!centreEquilibrium(G0, why)) return false;
    // The part of the image that does not depend on the remainder, -C (G0 + (G_X S + G_p) d +
    // curvature), and the first remainder made to hold it: nearly every cell spent a test on the
    // corners' guess before (CoGiRo +-2 mm: the first test now proves 3322 of 3801 cells; starting
    // at 1.25 |fixed| 362 of 3770; at 1.75 |fixed| 3874 of 3897, the wider remainders failing more
    // boxes).
    IntervalVector fixed(dof_);
    for (int r = 0; r < dof_; ++r) {
      Interval k = -(*curved)[r];
      for (int m = 0; m < dof_; ++m) k -= c_.C(r, m) * G0[m];
      for (int a : all_) k -= firstOrder_(r, a) * t_[a];
      fixed[r] = k;
    }
    c_.W = holdingFixed(c_.W, fixed);
    for (int attempt = 0; attempt < kInflations; ++attempt) {
      IntervalVector Xhull = cellPredictedPoses();
      for (int j = 0; j < dof_; ++j) Xhull[j] += c_.W[j];
      const PoseGeometry poses(robot_, Xhull);
      std::vector<IntervalVector> Y;
      if (!provesCables(Span::Cell, c_.W, poses, remainders_, Y, why)) return false;
      std::vector<CableGeometry> geometry;
      std::vector<RotatedCable> rotated;
      for (int i = 0; i < n_; ++i) {
        const auto an = cellForces(i, Span::Cell, c_.W, Y[i]);
        const auto F = axisForces(frames_[i], an);
        geometry.push_back(poses.cable(i, F[0], F[1]));
        rotated.push_back(cellCable(i, Span::Cell, c_.W, Y[i], an));
      }
      const PoseStiffness s = poseStiffness(geometry, rotated, frames_);
      // C G_X W = fixed, -C (G0 + (G_X S + G_p)(centre) d + curvature), solved row by row
      // (solvedRowByRow), unique in W where C G_X is an H-matrix there. Without a positive
      // diagonal: the Krawczyk image fixed + (I - C G_X) W, unique where it lies inside W.
      // C applied cable by cable (preconditionedGX): CoGiRo, E in [0.95 E, E] and L0 +-1 mm, 36
      // cells in 71 tries, 157 in 313 with C times the sum; every L0 +-2 mm, 485 in 807, 701 in
      // 1239; E in [0.8 E, E] with L0 +-0.25 mm, cut where its tubes failed, 249 in 497, 3052 in
      // 6103.
      const IntervalMatrix CGX = s.preconditionedGX(c_.C);
      if (const auto K = solvedRowByRow(CGX, fixed, c_.W)) {
        if (insideInterior(*K, c_.W) && certainlyHMatrix(CGX, c_.W)) {
          proven(*K, Y);
          return true;
        }
        c_.W = inflatedByModel(*K, c_.W, fixed, comparisonMatrix(CGX));
        continue;
      }
      const IntervalMatrix E = identityMinus(CGX);
      const IntervalVector K = krawczykImage(fixed, E, c_.W);
      if (insideInterior(K, c_.W)) {
        proven(K, Y);
        return true;
      }
      c_.W = inflated(K, c_.W, fixed, E);
    }
    why = "the pose's Krawczyk test does not contract (the box is too wide)";
    return false;
  }

  // The pose's test proved: the solution is unique in the remainder tried and lies in K, each
  // cable's forces in Y.
  void proven(const IntervalVector& K, const std::vector<IntervalVector>& Y) {
    c_.uniqueIn = c_.W;
    c_.W = K;
    for (int i = 0; i < n_; ++i) c_.cables[i].Y = Y[i];
  }

  const SquareSystem& system_;
  const Robot& robot_;
  const IntervalParameters& P_;
  const int n_, dof_;
  const Eigen::VectorXd u_;
  const CableParameters mid_;  // mid P, where the branch u_ was solved
  PoseCell c_;
  const Eigen::MatrixXd M_;                    // the cell's directions in (L0, kappa)
  const std::vector<Interval> t_;              // its extents along them
  const std::vector<Interval> tZero_;          // the centre's
  const bool curved_;                          // the cell predicts the branch to second order
  std::vector<int> all_;                       // 0 .. m - 1
  PairForm curveAlongCell_;                    // the pose's second derivatives along the directions
  std::vector<PairForm> cableCurves_;          // every cable's rotated forces' along them
  std::vector<IntervalVector> curveOverCell_;  // the range of each over the cell
  Eigen::MatrixXd St_;                         // the pose's tangent along the directions, S M
  std::vector<PoseCell::Cable> alongCell_;     // every cable's forces along them: S_i M
  std::vector<Interval> hullOffsets_;          // a slice's hull, p - p~ (empty for other cells)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<Eigen::Matrix2d> cableC_, frames_;
  std::vector<IntervalVector> remainders_;
  std::vector<Interval> kappa_;  // the compliances over P
  IntervalMatrix firstOrder_;    // C (G_X S + G_p) at the centre: zero but for rounding
  std::vector<IntervalVector> centreResidual_;     // every cable's rho at the centre
  std::vector<IntervalMatrix> centreSlope_;        // every cable's tangentSlope at the centre
  std::vector<IntervalVector> secondOrder_;        // every cable's second-order term over the cell
  std::vector<IntervalVector> beyondSecondOrder_;  // its elastic stretch's higher orders (curve)
  std::vector<PredictionForms> predictionForms_;
  // The cables' geometry at the centre's pose and over the tangent's poses X~ + S d.
  std::optional<PoseGeometry> atCentre_, alongPrediction_;
  std::vector<RotatedCable> atCentreCables_;  // every cable at the centre's forces (A, L0~, kappa~)
  int slackCable_ = -1;   // a cable whose slice's forces reach Fx <= 0 where its test failed
  int failedCable_ = -1;  // the cable whose test failed
  bool predictionFailed_ = false;  // a cable's test failed on the predicted branch (w = 0)
};

}  // namespace

ParameterCell axisCell(const IntervalParameters& P) {
  ParameterCell cell{P, midpoint(P), {}, {}, false};
  const std::vector<Interval> d = coordinateOffsets(P, coordinatesOf(cell.centre), P);
  std::vector<int> wide;
  for (int k = 0; k < static_cast<int>(d.size()); ++k)
    if (!exactlyZero(d[k])) wide.push_back(k);
  cell.directions =
      Eigen::MatrixXd::Zero(static_cast<int>(d.size()), static_cast<int>(wide.size()));
  for (std::size_t a = 0; a < wide.size(); ++a) {
    cell.directions(wide[a], static_cast<int>(a)) = 1;
    cell.extents.push_back(d[wide[a]]);
  }
  return cell;
}

ParameterCell parallelotopeCell(const IntervalParameters& within, const CableParameters& centre,
                                const Eigen::MatrixXd& M, const std::vector<Interval>& T) {
  const int n = static_cast<int>(centre.L0.size());
  ParameterCell cell{within, centre, M, T, true};
  for (int i = 0; i < n; ++i) {
    Interval L0(centre.L0[i]), kappa = 1.0 / Interval(centre.E[i]);
    for (std::size_t a = 0; a < T.size(); ++a) {
      L0 += M(i, static_cast<int>(a)) * T[a];
      kappa += M(n + i, static_cast<int>(a)) * T[a];
    }
    if (!certainlyPositive(kappa) || !certainlyPositive(L0))
      throw std::invalid_argument("a parameter cell reaches a rest length or compliance <= 0");
    cell.hull.L0[i] = intersect(L0, within.L0[i]);
    cell.hull.E[i] = intersect(1.0 / kappa, within.E[i]);
    if (cell.hull.L0[i].lo > cell.hull.L0[i].hi || cell.hull.E[i].lo > cell.hull.E[i].hi)
      throw std::invalid_argument("a slice of parameters misses its box");
  }
  return cell;
}

std::optional<PoseCell> provePoseCell(const SquareSystem& system, const ParameterCell& cell,
                                      const Eigen::VectorXd& uTilde, TubeFailure* failure) {
  return PoseProver(system, cell, uTilde).prove(failure);
}

std::optional<PoseCell> provePoseCell(const SquareSystem& system, const IntervalParameters& P,
                                      const Eigen::VectorXd& uTilde, TubeFailure* failure) {
  return provePoseCell(system, axisCell(P), uTilde, failure);
}

}  // namespace cdpr
