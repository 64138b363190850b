#pragma once

#include <ceres/ceres.h>

#include "slam_core/graph/PoseGraph2d.h"

// How the pose graphs set Ceres up (a private header of slam_core: Ceres is not part of its
// interface).
namespace slamsim::core::pose_graph {

// nullptr (plain least squares) for kNone; the caller owns the result.
inline ceres::LossFunction* makeLoss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(scale);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(scale);
    case RobustLoss::kNone:
      break;
  }
  return nullptr;
}

inline void configureLinearSolver(ceres::Solver::Options& options) {
  // Sparse Cholesky on the normal equations is what makes thousands of vertices cheap. Eigen's
  // simplicial factorisation comes first: on 2D pose graphs it beat CHOLMOD's supernodal one
  // (which leans on whatever BLAS is installed) by 2-3x, and its bits do not depend on that
  // BLAS. The iterative fallback needs no sparse library and never forms a dense matrix.
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else {
    options.linear_solver_type = ceres::CGNR;
    options.preconditioner_type = ceres::JACOBI;
  }
}

}  // namespace slamsim::core::pose_graph
