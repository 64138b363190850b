#include "slam_core/graph/PoseGraph2d.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "PoseGraphSolver.h"

namespace slamsim::core {
namespace {

// Wraps into [-pi, pi) with floor, whose derivative Ceres' Jet defines as 0, so the residual
// stays smooth across the cut and yaw itself needs no manifold (as in Ceres' pose_graph_2d).
template <typename T>
T wrapAngle(const T& angle) {
  using std::floor;
  const T two_pi(2.0 * M_PI);
  return angle - two_pi * floor((angle + T(M_PI)) / two_pi);
}

// Residual of one edge, g2o's EDGE_SE2 error e = m⁻¹ ∘ (a⁻¹ ∘ b), whitened as U·e with
// UᵀU = information so that |U·e|² is the Mahalanobis distance.
struct RelativePoseError {
  RelativePoseError(const Pose2& measurement, const Eigen::Matrix3d& information)
      : measurement_(measurement),
        cos_m_(std::cos(measurement.yaw)),
        sin_m_(std::sin(measurement.yaw)),
        sqrt_information_(information.llt().matrixU()) {}

  // a, b: (x, y, yaw) of the edge's `from` and `to` vertices.
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    using std::cos;
    using std::sin;
    const T cos_a = cos(a[2]);
    const T sin_a = sin(a[2]);
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    // Predicted pose of b in a's frame, minus the measured one, rotated into the measurement's
    // frame (the frame g2o's information refers to).
    const T px = cos_a * dx + sin_a * dy - T(measurement_.x);
    const T py = -sin_a * dx + cos_a * dy - T(measurement_.y);
    Eigen::Matrix<T, 3, 1> error;
    error << T(cos_m_) * px + T(sin_m_) * py, T(-sin_m_) * px + T(cos_m_) * py,
        wrapAngle(b[2] - a[2] - T(measurement_.yaw));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> whitened(residual);
    whitened = sqrt_information_.cast<T>() * error;
    return true;
  }

 private:
  Pose2 measurement_;
  double cos_m_;
  double sin_m_;
  Eigen::Matrix3d sqrt_information_;
};

using pose_graph::makeLoss;

using State = std::vector<std::array<double, 3>>;

// Squared whitened residual of an edge at `state`.
double squaredError(const PoseGraphEdge& edge, const State& state) {
  const RelativePoseError error(edge.measurement, edge.information);
  double residual[3];
  error(state[static_cast<std::size_t>(edge.from)].data(),
        state[static_cast<std::size_t>(edge.to)].data(), residual);
  return residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2];
}

// Ceres' cost 0.5 * sum rho(s), with `closure_loss` (nullptr: quadratic) on loop closures;
// fills `closures` with each closure's chi2 and weight rho'(s) when given.
double evaluate(const std::vector<PoseGraphEdge>& edges, const State& state,
                const ceres::LossFunction* closure_loss,
                std::vector<LoopClosureResidual>* closures) {
  double cost = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double chi2 = squaredError(edges[i], state);
    double rho[3] = {chi2, 1.0, 0.0};
    if (edges[i].loop_closure && closure_loss != nullptr) closure_loss->Evaluate(chi2, rho);
    cost += 0.5 * rho[0];
    if (edges[i].loop_closure && closures != nullptr) closures->push_back({i, chi2, rho[1]});
  }
  return cost;
}

// The loss scales to solve with, in order. Huber is convex and needs one stage. Cauchy is not:
// started from dead-reckoned poses whose drift puts every true closure hundreds of sigmas off,
// it would treat them all as outliers and leave the loop open. So it starts wide enough that
// each closure keeps at least half its weight and narrows by kScaleStep per stage to the
// requested scale (graduated non-convexity); each stage starts from the previous solution.
// A step of 4 kept every closure of 300 seeded drift/outlier cases; 16 lost some.
std::vector<double> lossScales(const PoseGraphOptions& options,
                               const std::vector<PoseGraphEdge>& edges, const State& state) {
  constexpr double kScaleStep = 4.0;
  const double target = options.loop_closure_loss_scale;
  if (options.loop_closure_loss != RobustLoss::kCauchy || !options.graduated_loss) return {target};
  double largest = 0.0;
  for (const PoseGraphEdge& edge : edges) {
    if (edge.loop_closure) largest = std::max(largest, std::sqrt(squaredError(edge, state)));
  }
  std::vector<double> scales;
  for (double scale = largest; scale > target; scale /= kScaleStep) scales.push_back(scale);
  scales.push_back(target);
  return scales;
}

// `final_stage`: the last solve, whose answer the caller sees. Intermediate stages of the loss
// schedule only need to bring the poses near their basin, so they keep Ceres' default tolerances.
ceres::Solver::Options solverOptions(int max_iterations, bool final_stage) {
  ceres::Solver::Options options;
  pose_graph::configureLinearSolver(options);
  options.max_num_iterations = max_iterations;
  if (final_stage) {
    // Tighter than Ceres' defaults (1e-6, 1e-8): a pose graph's cost is flat near its minimum,
    // so a relative cost change of 1e-6 left poses of a 5000-vertex graph off by millimetres;
    // 1e-10 brings that to micrometres for a few more iterations.
    options.function_tolerance = 1e-10;
    options.parameter_tolerance = 1e-10;
  }
  options.num_threads = 1;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = ceres::SILENT;
  return options;
}

bool isVertex(int id, std::size_t count) { return id >= 0 && static_cast<std::size_t>(id) < count; }

std::string notAVertex(const char* what, int id, std::size_t count) {
  return std::string("PoseGraph2d: ") + what + " " + std::to_string(id) +
         " is not a vertex (have " + std::to_string(count) + ")";
}

}  // namespace

Eigen::Matrix3d diagonalInformation(double sigma_translation, double sigma_rotation) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  information(0, 0) = information(1, 1) = 1.0 / (sigma_translation * sigma_translation);
  information(2, 2) = 1.0 / (sigma_rotation * sigma_rotation);
  return information;
}

int PoseGraph2d::addVertex(const Pose2& pose) {
  vertices_.push_back(pose);
  return static_cast<int>(vertices_.size()) - 1;
}

void PoseGraph2d::addEdge(const PoseGraphEdge& edge) {
  if (!isVertex(edge.from, vertices_.size())) {
    throw std::invalid_argument(notAVertex("edge.from", edge.from, vertices_.size()));
  }
  if (!isVertex(edge.to, vertices_.size())) {
    throw std::invalid_argument(notAVertex("edge.to", edge.to, vertices_.size()));
  }
  if (edge.from == edge.to) {
    throw std::invalid_argument("PoseGraph2d: edge joins a vertex to itself");
  }
  const Eigen::Matrix3d& info = edge.information;
  const bool symmetric = info.allFinite() && (info - info.transpose()).cwiseAbs().maxCoeff() <=
                                                 1e-9 * info.cwiseAbs().maxCoeff();
  if (!symmetric || info.llt().info() != Eigen::Success) {
    throw std::invalid_argument("PoseGraph2d: edge information is not symmetric positive definite");
  }
  edges_.push_back(edge);
}

void PoseGraph2d::setVertex(int id, const Pose2& pose) {
  if (!isVertex(id, vertices_.size())) {
    throw std::out_of_range(notAVertex("id", id, vertices_.size()));
  }
  vertices_[static_cast<std::size_t>(id)] = pose;
}

const Pose2& PoseGraph2d::vertex(int id) const {
  if (!isVertex(id, vertices_.size())) {
    throw std::out_of_range(notAVertex("id", id, vertices_.size()));
  }
  return vertices_[static_cast<std::size_t>(id)];
}

PoseGraphSummary PoseGraph2d::optimize(const PoseGraphOptions& options) {
  if (options.max_iterations < 0) {
    throw std::invalid_argument("PoseGraph2d: max_iterations must not be negative");
  }
  if (options.loop_closure_loss != RobustLoss::kNone && !(options.loop_closure_loss_scale > 0.0)) {
    throw std::invalid_argument("PoseGraph2d: loop_closure_loss_scale must be positive");
  }
  PoseGraphSummary summary;
  if (vertices_.empty()) return summary;
  if (!isVertex(options.fixed_vertex, vertices_.size())) {
    throw std::invalid_argument(notAVertex("fixed_vertex", options.fixed_vertex, vertices_.size()));
  }

  // Ceres works on raw arrays; one (x, y, yaw) block per vertex keeps the problem small.
  State state(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    state[i] = {vertices_[i].x, vertices_[i].y, vertices_[i].yaw};
  }
  const std::unique_ptr<ceres::LossFunction> target_loss(
      makeLoss(options.loop_closure_loss, options.loop_closure_loss_scale));
  summary.initial_cost = evaluate(edges_, state, target_loss.get(), nullptr);

  const std::vector<double> scales = lossScales(options, edges_, state);
  // One loss object shared by every closure, so a stage only swaps what it wraps. Declared
  // before the problem, which does not own it, so it outlives the problem.
  std::unique_ptr<ceres::LossFunctionWrapper> closure_loss;
  if (options.loop_closure_loss != RobustLoss::kNone) {
    closure_loss = std::make_unique<ceres::LossFunctionWrapper>(
        makeLoss(options.loop_closure_loss, scales.front()), ceres::TAKE_OWNERSHIP);
  }
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (const PoseGraphEdge& edge : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(edge.measurement, edge.information));
    problem.AddResidualBlock(cost, edge.loop_closure ? closure_loss.get() : nullptr,
                             state[static_cast<std::size_t>(edge.from)].data(),
                             state[static_cast<std::size_t>(edge.to)].data());
  }
  double* fixed = state[static_cast<std::size_t>(options.fixed_vertex)].data();
  if (problem.HasParameterBlock(fixed)) problem.SetParameterBlockConstant(fixed);

  summary.converged = true;
  if (problem.NumResidualBlocks() > 0) {
    for (std::size_t k = 0; k < scales.size(); ++k) {
      if (closure_loss) {
        closure_loss->Reset(makeLoss(options.loop_closure_loss, scales[k]), ceres::TAKE_OWNERSHIP);
      }
      ceres::Solver::Summary stage;
      ceres::Solve(solverOptions(options.max_iterations, k + 1 == scales.size()), &problem, &stage);
      summary.iterations += stage.num_successful_steps + stage.num_unsuccessful_steps;
      summary.converged = stage.termination_type == ceres::CONVERGENCE;
    }
  }

  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    vertices_[i] = {state[i][0], state[i][1], normalizeAngle(state[i][2])};
  }
  summary.final_cost = evaluate(edges_, state, target_loss.get(), &summary.loop_closures);
  return summary;
}

}  // namespace slamsim::core
