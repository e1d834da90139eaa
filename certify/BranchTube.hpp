// The robot's branch over a box of parameters, enclosed as a tube around its tangent:
//   u(p) in u~ + T (S (q(p) - q~) + W)  for every p in P,
// q(p) = (L0, 1/E) the tube coordinates (a cable is linear in its compliance 1/E), u~ a solution
// at the centre, T S ~ du/dq there (any point matrix), W a small remainder box, T the rotation of
// every cable's forces onto its chord (CableFrames: where stiff cables are well-conditioned).
//
// Proof: the parametric Krawczyk operator applied to the remainder w. A box hull of the branch
// over P is fat in the 2n + dof unknowns while the branch itself is a 2n-parameter sheet: on the
// hull, H_u varies in directions the branch never takes, and the Krawczyk contraction fails on
// parameter boxes a few percent wide. Along the tangent the variation of H_u is that of the
// branch alone (its directional second derivatives), and the first-order change of H cancels in
// G(0, q) = H(u~ + T S (q - q~), q), which leaves a second-order remainder. K inside the interior
// of W proves, for every p in P, exactly one solution in the slice u~ + T (S (q(p) - q~) + W),
// and encloses it; K is the preconditioned system's rows solved one after the other
// (certify/HansenSengupta, unique where C H_u is an H-matrix over W) where that proves, else the
// Krawczyk image.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "certify/PreconditionedJacobian.hpp"

namespace cdpr {

// The tube's parameter coordinates, in H_p's column order: L0_1..L0_n [m], then the compliances
// kappa_i = 1/E_i [1/Pa], in which a cable's equations are linear (so the tube's tangent is
// nearly exact along them and their second derivatives carry no interval width), then the load's
// entries when P has one.
std::vector<Interval> tubeCoordinates(const IntervalParameters& P);
// P's offsets from the centre (given in those coordinates) of a proof over the box `proven`; a
// P of another layout (a load where the centre has none, or none where it has one) is a logic
// error, thrown, never read past. A modulus `proven` holds at a point is the centre's exactly
// (the proofs evaluate it there, not at 1 / kappa~): where P holds the same, its offset is 0, not
// 1/E - kappa~ of rounding width, which would make the column count as varying.
std::vector<Interval> coordinateOffsets(const IntervalParameters& P,
                                        const std::vector<double>& centre,
                                        const IntervalParameters& proven);
// The compliance 1/E [1/Pa] at which a proof over `proven` evaluates its centre: `proven`'s own
// where it holds E at a point, else the centre's kappa~ (a double, exact as a coordinate).
Interval centreCompliance(const IntervalParameters& proven, const std::vector<double>& centre,
                          int cable);
// A derivative's modulus columns (per Pa) turned into compliance columns over P:
// d/dkappa = -E^2 d/dE (toModulusColumns's inverse).
void toComplianceColumns(IntervalMatrix& Y, const IntervalParameters& P);
// The point p's lengths and compliances (L0, kappa = 1/E): the first 2n coordinates.
std::vector<double> coordinatesOf(const CableParameters& p);
// The parameters at the offsets dv from the point `centre` in those coordinates (2n of them, or
// with the load's entries after them).
CableParameters parametersAtOffsets(const CableParameters& centre, const Eigen::VectorXd& dv);

// H_p's E columns (per Pa) turned into compliance columns: dH/dkappa = -E^2 dH/dE at the point p.
void toComplianceColumns(Eigen::MatrixXd& Hp, const CableParameters& p);
// A derivative's compliance columns (per unit of kappa) turned into E columns over the box Q:
// d/dE = -kappa^2 d/dkappa.
void toModulusColumns(IntervalMatrix& Y, const IntervalParameters& Q);

// The corners of the offsets box d tried for a first remainder: every corner of its first `bits`
// sides that are not points, the others alternating (at most 2^bits corners).
std::vector<Eigen::VectorXd> remainderGuessCorners(const std::vector<Interval>& d, int bits);

struct BranchTube {
  IntervalParameters box;      // P
  std::vector<double> center;  // p~ in tube coordinates (L0, kappa)
  Eigen::VectorXd uTilde;      // solution at p~ (scaled unknowns)
  // The proof is made in the cables' frames: u = u~ + T (S (p - p~) + w), rows R H.
  CableFrames frames;
  Eigen::MatrixXd S;  // tangent in the frames: N x 2n
  IntervalVector W;   // proven remainder, in the frames: every solution of the slice lies here
  IntervalVector uniqueIn;  // the remainder box the test was applied to: one solution only there
  int enclosures = 0;       // of the second derivatives, made to prove it (most of its cost)
  // What sensitivities over sub-boxes reuse (all in the frames, H_u meaning R H_u T). A tube of
  // a point box encloses H_u and H_p over its whole remainder instead, and has no derivatives:
  // the second derivatives serve the offsets in the parameters, of which a point has none.
  Eigen::MatrixXd C;                 // ~ H_u(u~, p~)^-1
  IntervalMatrix identityMinusCJ;    // I - C H_u(u~, p~); over u~ + T uniqueIn for a point
  IntervalMatrix CJp;                // C H_p(u~, p~); over u~ + T uniqueIn for a point
  std::vector<IntervalMatrix> CDu;   // C d(H_u)/d(direction k of the tangent), k < 2n
  std::vector<IntervalMatrix> CDp;   // C d(H_p)/d(direction k)
  std::vector<IntervalMatrix> CdHu;  // C d(H_u)/du_j, j < N
  std::vector<IntervalMatrix> CdHp;  // C d(H_p)/du_j

  // The offsets Q - p~ of a sub-box, in tube coordinates.
  std::vector<Interval> offsets(const IntervalParameters& Q) const;
  // Encloses u(p) for every p in the sub-box Q of P.
  IntervalVector enclosure(const IntervalParameters& Q) const;
  // The tangent's prediction of u at p (a point estimate).
  Eigen::VectorXd predict(const CableParameters& p) const;
};

// Why a tube was not proven.
struct TubeFailure {
  std::string reason;
  // When the tangent itself takes a cable's horizontal force to 0 on the box: that cable
  // (0-based), and the corner of the box where the tangent makes its force lowest, where the
  // caller can look at the branch to tell a slack cable from a box too wide for the tube.
  int cable = -1;
  CableParameters lowestCorner;
  // When the Krawczyk test did not contract: the tube coordinate (H_p's column) that weighed
  // most in it, the side a cut should halve; -1 when unknown. A pose cell names the column that
  // turns its failed cable's force most in the cable's chord frame.
  int heaviestColumn = -1;
  // When it did not contract: how many times to halve each tube coordinate for its contraction
  // to fall where the tubes of the pieces prove, predicted from the least contraction it met at
  // rates measured per halving; empty when no cut beyond a bisection is predicted.
  std::vector<int> halvings;
  // When the proof failed far from holding (a pose cell whose cables fail on the tangent's line,
  // before any remainder of the pose): how many times to halve the box at once, the first time
  // along heaviestColumn's side (if any), then each piece along its own widest side; 0: one
  // bisection, as the fields above choose it.
  int widestHalvings = 0;
  // Where the tube failed on a box of moduli and lengths of taut stiff cables, and the pose cell
  // after it: its pieces try the pose cell alone (proveBranch's cellAlone).
  bool tubeSpent = false;
  // When its Krawczyk test ran: the magnitude of its residual C G(0, P) per unknown (in its
  // cables' frames), which a piece of the box can take for the shape of its first remainder.
  std::vector<double> residual;
};

// The first remainder of a tube on a piece of a box whose tube failed: that tube's residual and
// how many times the box was halved to make the piece. The corners' Newton corrections guess a
// remainder the interval residual exceeds by a factor that differs between unknowns; the failed
// tube's residual has the right shape, and its size falls with every halving.
struct RemainderHint {
  std::vector<double> residual;
  int halvings = 0;
};

// Proves the tube over P around uTilde (a solution at mid P); nullopt when no remainder box tried
// is proven, with the reason in *failure if given: the tangent takes a cable's Fx to 0 on the box,
// a Krawczyk test that does not contract (box too wide), singular H_u.
std::optional<BranchTube> proveTube(const SquareSystem& system, const IntervalParameters& P,
                                    const Eigen::VectorXd& uTilde, TubeFailure* failure = nullptr,
                                    const RemainderHint* hint = nullptr);

// Whether the set S lies, at the point q of the tube's box, where the tube has proven its solution
// unique (u~ + T (S d(q) + uniqueIn)): then the one solution in S, if any, is the tube's. S is
// given in another tube's frame as that tube's enclosure at q, so that neither is widened to a
// box in u first.
bool enclosedWhereUnique(const BranchTube& tube, const BranchTube& other,
                         const IntervalParameters& q);

// Whether the box U (scaled unknowns) lies, at the point q of the tube's box, where the tube has
// proven its solution unique.
bool boxWhereUnique(const BranchTube& tube, const IntervalParameters& q, const IntervalVector& U);

// Whether two tubes follow the same solution at the point q of both boxes: one's enclosure there
// lies where the other's solution is unique.
bool slicesNest(const BranchTube& a, const BranchTube& b, const IntervalParameters& q);

// Whether the tube `inner` (over a sub-box of outer's, or a point) follows the same branch as
// `outer`: their slices nest at inner's centre.
bool followsBranch(const BranchTube& inner, const BranchTube& outer);

// Encloses du/dp (N x 2n, scaled unknowns per parameter unit) over the sub-box Q of the tube's
// box: the linear Krawczyk iteration Y = -C H_p + (I - C H_u) Y on the tube; nullopt if it
// does not contract.
std::optional<IntervalMatrix> sensitivityEnclosure(const BranchTube& tube,
                                                   const IntervalParameters& Q);

}  // namespace cdpr
