#include "model/InverseKinematicsSystem.hpp"

#include "model/InverseKinematicsAssembly.hpp"

namespace cdpr {

InverseKinematicsSystem::InverseKinematicsSystem(const Robot& robot, Eigen::VectorXd pose,
                                                 std::vector<ClosureCondition> closure,
                                                 std::vector<double> E, Scaling scaling)
    : robot_(robot),
      pose_(std::move(pose)),
      closure_(std::move(closure)),
      E_(std::move(E)),
      scaling_(scaling) {}

std::vector<int> InverseKinematicsSystem::positiveVariables() const {
  std::vector<int> idx;
  const int n = robot_.cableCount();
  for (int i = 0; i < n; ++i) idx.push_back(2 * i);
  for (int i = 0; i < n; ++i) idx.push_back(2 * n + i);
  return idx;
}

void InverseKinematicsSystem::residual(const Eigen::VectorXd& v, Eigen::VectorXd& H) const {
  if (robot_.dof() == 3)
    evaluate<3>(v, H, nullptr);
  else
    evaluate<6>(v, H, nullptr);
}

void InverseKinematicsSystem::linearize(const Eigen::VectorXd& v, Eigen::VectorXd& H,
                                        Eigen::MatrixXd& J) const {
  if (robot_.dof() == 3)
    evaluate<3>(v, H, &J);
  else
    evaluate<6>(v, H, &J);
}

template <int Dof>
void InverseKinematicsSystem::evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& H,
                                       Eigen::MatrixXd* J) const {
  H.resize(size());
  if (J) J->setZero(size(), size());
  std::vector<double> values;
  for (const ClosureCondition& c : closure_) values.push_back(c.value);
  assembleInverseKinematics<Dof, double>(robot_, pose_, closure_, values.data(), E_, scaling_,
                                         v.data(), H.data(), J ? J->data() : nullptr);
}

}  // namespace cdpr
