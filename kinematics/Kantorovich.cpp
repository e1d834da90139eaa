#include "kinematics/Kantorovich.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace cdpr {

Eigen::VectorXd NormFrame::toFrame(const Eigen::VectorXd& du) const {
  const int dof = static_cast<int>(poseWeights.size());
  Eigen::VectorXd w(du.size());
  w.head(dof) = du.head(dof).cwiseQuotient(poseWeights);
  for (std::size_t c = 0; c < forceBlocks.size(); ++c) {
    const int r = dof + 2 * static_cast<int>(c);
    w.segment<2>(r) = forceBlocks[c].inverse() * du.segment<2>(r);
  }
  return w;
}

Eigen::MatrixXd NormFrame::toFrame(const Eigen::MatrixXd& M) const {
  const int dof = static_cast<int>(poseWeights.size());
  Eigen::MatrixXd W(M.rows(), M.cols());
  W.topRows(dof) = poseWeights.cwiseInverse().asDiagonal() * M.topRows(dof);
  for (std::size_t c = 0; c < forceBlocks.size(); ++c) {
    const int r = dof + 2 * static_cast<int>(c);
    W.middleRows<2>(r) = forceBlocks[c].inverse() * M.middleRows<2>(r);
  }
  return W;
}

double KantorovichTest::existenceRadius() const {
  if (!passed()) return std::numeric_limits<double>::infinity();
  if (omega == 0) return eta;
  return (1.0 - std::sqrt(1.0 - 2.0 * h)) / omega;
}

double KantorovichTest::uniquenessRadius() const {
  if (!passed()) return 0;
  if (omega == 0) return std::numeric_limits<double>::infinity();
  return (1.0 + std::sqrt(1.0 - 2.0 * h)) / omega;
}

namespace {

template <int Dof>
using LocalBlock = Eigen::Matrix<double, Dof + 2, Dof + 2, Eigen::RowMajor>;

template <int Dof>
Eigen::Map<const LocalBlock<Dof>> block(const std::vector<double>& data, int index) {
  constexpr int K = Dof + 2;
  return Eigen::Map<const LocalBlock<Dof>>(&data[static_cast<std::size_t>(index * K * K)]);
}

template <int Dof>
double lipschitzEstimate(const ContractedHessians& g, const NormFrame& T) {
  const int rows = Dof + 2 * g.cables;
  const auto& s = T.poseWeights;
  // Row i of Mw = T^-1 M combines at most two rows of M, since T is block diagonal. In the
  // coordinates w the local Hessian G becomes Tl^T G Tl, Tl = diag(pose weights, force block).
  double omega = 0;
  for (int i = 0; i < rows; ++i) {
    Eigen::Matrix<double, Dof, Dof> posePose = Eigen::Matrix<double, Dof, Dof>::Zero();
    double sum = 0;
    for (int c = 0; c < g.cables; ++c) {
      LocalBlock<Dof> gi;
      if (i < Dof) {
        gi = block<Dof>(g.G, i * g.cables + c) / s[i];
      } else {
        const int b = (i - Dof) / 2;
        const Eigen::RowVector2d mix = T.forceBlocks[b].inverse().row((i - Dof) % 2);
        gi = mix[0] * block<Dof>(g.G, (Dof + 2 * b) * g.cables + c) +
             mix[1] * block<Dof>(g.G, (Dof + 2 * b + 1) * g.cables + c);
      }
      // Pose-pose entries add up over the cables before the absolute value is taken (their
      // weights are the same for every cable); entries that involve one cable's forces belong
      // to that cable alone.
      posePose += gi.template topLeftCorner<Dof, Dof>();
      const Eigen::Matrix2d& B = T.forceBlocks[c];
      const Eigen::Matrix<double, Dof, 2> side =
          s.head<Dof>().asDiagonal() * gi.template topRightCorner<Dof, 2>() * B;
      sum += 2.0 * side.cwiseAbs().sum();
      sum += (B.transpose() * gi.template bottomRightCorner<2, 2>() * B).cwiseAbs().sum();
    }
    sum += (s.head<Dof>().asDiagonal() * posePose * s.head<Dof>().asDiagonal()).cwiseAbs().sum();
    omega = std::max(omega, sum);
  }
  return omega;
}

template <int Dof>
ContractedHessians contract(const CableHessians& h, const Eigen::MatrixXd& M) {
  constexpr int K = Dof + 2;
  ContractedHessians g;
  g.dof = Dof;
  g.cables = h.cables;
  g.G.assign(static_cast<std::size_t>(M.rows() * h.cables * K * K), 0.0);
  for (int l = 0; l < M.rows(); ++l)
    for (int c = 0; c < h.cables; ++c) {
      Eigen::Map<LocalBlock<Dof>> sum(&g.G[static_cast<std::size_t>((l * h.cables + c) * K * K)]);
      for (int o = 0; o < h.outputs; ++o) {
        const int e = c * h.outputs + o;
        sum += M(l, h.row[e]) * block<Dof>(h.hessian, e);
      }
    }
  return g;
}

}  // namespace

ContractedHessians contractHessians(const CableHessians& h, const Eigen::MatrixXd& M) {
  return h.dof == 3 ? contract<3>(h, M) : contract<6>(h, M);
}

double newtonLipschitzEstimate(const ContractedHessians& g, const NormFrame& T) {
  return g.dof == 3 ? lipschitzEstimate<3>(g, T) : lipschitzEstimate<6>(g, T);
}

KantorovichTest kantorovichTest(const Eigen::MatrixXd& Mw, const Eigen::VectorXd& H, double omega) {
  KantorovichTest t;
  // Infinity norm of a matrix: the largest absolute row sum.
  t.beta = Mw.cwiseAbs().rowwise().sum().maxCoeff();
  t.omega = omega;
  t.eta = (Mw * H).lpNorm<Eigen::Infinity>();
  t.h = t.omega * t.eta;
  if (!std::isfinite(t.h)) t.h = std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace cdpr
