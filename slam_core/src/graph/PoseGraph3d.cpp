#include "slam_core/graph/PoseGraph3d.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "PoseGraphSolver.h"

namespace slamsim::core {
namespace {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

// Shortest-arc slerp written with Ceres' angle-axis conversions, which keep their derivatives
// finite at a zero angle (consecutive keyframes of a straight drive have the same attitude).
template <typename T>
Eigen::Quaternion<T> slerp(const Eigen::Quaternion<T>& a, const Eigen::Quaternion<T>& b,
                           double fraction) {
  Eigen::Quaternion<T> relative = a.conjugate() * b;
  if (relative.w() < T(0.0)) relative.coeffs() = -relative.coeffs();
  const T wxyz[4] = {relative.w(), relative.x(), relative.y(), relative.z()};
  T angle_axis[3];
  ceres::QuaternionToAngleAxis(wxyz, angle_axis);
  for (T& c : angle_axis) c *= T(fraction);
  T step[4];
  ceres::AngleAxisToQuaternion(angle_axis, step);
  return a * Eigen::Quaternion<T>(step[0], step[1], step[2], step[3]);
}

// The body's pose between two vertices as PositionFactor3d and GravityFactor3d model it.
template <typename T, typename Factor>
void interpolateBody(const Factor& f, const Vector3<T>& p_a, const Eigen::Quaternion<T>& q_a,
                     const Vector3<T>& p_b, const Eigen::Quaternion<T>& q_b, Vector3<T>& p,
                     Eigen::Quaternion<T>& q) {
  const Eigen::Quaternion<T> q_from =
      q_a * Eigen::Quaterniond(f.from_offset.rotation()).template cast<T>();
  const Vector3<T> p_from = q_a * f.from_offset.translation().template cast<T>() + p_a;
  const Eigen::Quaternion<T> q_to =
      q_b * Eigen::Quaterniond(f.to_offset.rotation()).template cast<T>();
  const Vector3<T> p_to = q_b * f.to_offset.translation().template cast<T>() + p_b;
  const double w = f.fraction;
  q = slerp(q_from, q_to, w);
  p = T(1.0 - w) * p_from + T(w) * p_to;
}

// PositionFactor3d's model: the body point at the interpolation of the two pose estimates.
template <typename T>
Vector3<T> predict(const PositionFactor3d& f, const Vector3<T>& p_a,
                   const Eigen::Quaternion<T>& q_a, const Vector3<T>& p_b,
                   const Eigen::Quaternion<T>& q_b) {
  Vector3<T> p;
  Eigen::Quaternion<T> q;
  interpolateBody(f, p_a, q_a, p_b, q_b, p, q);
  return q * f.point_in_body.template cast<T>() + p;
}

// Ceres' pose_graph_3d residual: the relative translation's error in `from`'s frame and twice
// the vector part of the rotation error, whitened by U with UᵀU = information.
struct RelativePoseError3d {
  explicit RelativePoseError3d(const RelativePoseEdge3d& edge)
      : p_(edge.measurement.translation()),
        q_(edge.measurement.rotation()),
        sqrt_information_(edge.information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* residual) const {
    const Eigen::Map<const Vector3<T>> p_a(pa), p_b(pb);
    const Eigen::Map<const Eigen::Quaternion<T>> q_a(qa), q_b(qb);
    const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab = q_a_inverse * q_b;
    const Vector3<T> p_ab = q_a_inverse * (p_b - p_a);
    const Eigen::Quaternion<T> dq = q_.template cast<T>() * q_ab.conjugate();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r.template head<3>() = p_ab - p_.template cast<T>();
    r.template tail<3>() = T(2.0) * dq.vec();
    r.applyOnTheLeft(sqrt_information_.template cast<T>());
    return true;
  }

 private:
  Eigen::Vector3d p_;
  Eigen::Quaterniond q_;
  Matrix6d sqrt_information_;
};

struct PositionError3d {
  explicit PositionError3d(const PositionFactor3d& factor)
      : factor_(factor), sqrt_information_(factor.information.llt().matrixU()) {}

  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* residual) const {
    const Vector3<T> predicted =
        predict(factor_, Vector3<T>(Eigen::Map<const Vector3<T>>(pa)),
                Eigen::Quaternion<T>(Eigen::Map<const Eigen::Quaternion<T>>(qa)),
                Vector3<T>(Eigen::Map<const Vector3<T>>(pb)),
                Eigen::Quaternion<T>(Eigen::Map<const Eigen::Quaternion<T>>(qb)));
    Eigen::Map<Vector3<T>> r(residual);
    r = sqrt_information_.template cast<T>() * (predicted - factor_.measured.template cast<T>());
    return true;
  }
  // A factor on one vertex (from == to): Ceres takes a parameter block once per residual.
  template <typename T>
  bool operator()(const T* p, const T* q, T* residual) const {
    return (*this)(p, q, p, q, residual);
  }

 private:
  PositionFactor3d factor_;
  Eigen::Matrix3d sqrt_information_;
};

// The world's up seen in the interpolated body frame, against the measured one, in sigmas
// (for small tilts the difference of the unit vectors is the tilt angle; its component along
// up is second order).
struct GravityError3d {
  explicit GravityError3d(const GravityFactor3d& factor) : factor_(factor) {}

  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* residual) const {
    Vector3<T> p;
    Eigen::Quaternion<T> q;
    interpolateBody(factor_, Vector3<T>(Eigen::Map<const Vector3<T>>(pa)),
                    Eigen::Quaternion<T>(Eigen::Map<const Eigen::Quaternion<T>>(qa)),
                    Vector3<T>(Eigen::Map<const Vector3<T>>(pb)),
                    Eigen::Quaternion<T>(Eigen::Map<const Eigen::Quaternion<T>>(qb)), p, q);
    const Vector3<T> up = q.conjugate() * Vector3<T>(T(0.0), T(0.0), T(1.0));
    Eigen::Map<Vector3<T>> r(residual);
    r = (up - factor_.up_in_body.template cast<T>()) / T(factor_.sigma);
    return true;
  }
  template <typename T>
  bool operator()(const T* p, const T* q, T* residual) const {
    return (*this)(p, q, p, q, residual);
  }

 private:
  GravityFactor3d factor_;
};

bool isVertex(int id, std::size_t count) { return id >= 0 && static_cast<std::size_t>(id) < count; }

std::string notAVertex(const char* what, int id, std::size_t count) {
  return std::string("PoseGraph3d: ") + what + " " + std::to_string(id) +
         " is not a vertex (have " + std::to_string(count) + ")";
}

template <int N>
bool symmetricPositiveDefinite(const Eigen::Matrix<double, N, N>& m) {
  const double largest = m.cwiseAbs().maxCoeff();
  return m.allFinite() && (m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * largest &&
         m.llt().info() == Eigen::Success;
}

using pose_graph::makeLoss;

ceres::Solver::Options solverOptions(int max_iterations, bool final_stage) {
  ceres::Solver::Options options;
  pose_graph::configureLinearSolver(options);
  options.max_num_iterations = max_iterations;
  if (final_stage) {
    // Millimetre measurements over hundreds of metres: Ceres' default relative tolerances stop
    // while the poses still move by more than the measurements' sigma.
    options.function_tolerance = 1e-12;
    options.parameter_tolerance = 1e-12;
  }
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  return options;
}

}  // namespace

Matrix6d diagonalInformation3d(double sigma_translation, double sigma_rotation) {
  Matrix6d information = Matrix6d::Zero();
  information.diagonal().head<3>().setConstant(1.0 / (sigma_translation * sigma_translation));
  information.diagonal().tail<3>().setConstant(1.0 / (sigma_rotation * sigma_rotation));
  return information;
}

Eigen::Vector3d predictedPosition(const PositionFactor3d& factor, const Eigen::Isometry3d& from,
                                  const Eigen::Isometry3d& to) {
  return predict<double>(factor, from.translation(), Eigen::Quaterniond(from.rotation()),
                         to.translation(), Eigen::Quaterniond(to.rotation()));
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double fraction) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = slerp(Eigen::Quaterniond(a.rotation()), Eigen::Quaterniond(b.rotation()), fraction)
                     .normalized()
                     .toRotationMatrix();
  out.translation() = (1.0 - fraction) * a.translation() + fraction * b.translation();
  return out;
}

int PoseGraph3d::addVertex(const Eigen::Isometry3d& pose) {
  translations_.push_back(pose.translation());
  rotations_.push_back(Eigen::Quaterniond(pose.rotation()).normalized());
  return static_cast<int>(translations_.size()) - 1;
}

void PoseGraph3d::addEdge(const RelativePoseEdge3d& edge) {
  if (!isVertex(edge.from, vertexCount())) {
    throw std::invalid_argument(notAVertex("edge.from", edge.from, vertexCount()));
  }
  if (!isVertex(edge.to, vertexCount())) {
    throw std::invalid_argument(notAVertex("edge.to", edge.to, vertexCount()));
  }
  if (edge.from == edge.to)
    throw std::invalid_argument("PoseGraph3d: edge joins a vertex to itself");
  if (!symmetricPositiveDefinite<6>(edge.information)) {
    throw std::invalid_argument("PoseGraph3d: edge information is not symmetric positive definite");
  }
  edges_.push_back(edge);
}

void PoseGraph3d::addPositionFactor(const PositionFactor3d& factor) {
  if (!isVertex(factor.from, vertexCount())) {
    throw std::invalid_argument(notAVertex("factor.from", factor.from, vertexCount()));
  }
  if (!isVertex(factor.to, vertexCount())) {
    throw std::invalid_argument(notAVertex("factor.to", factor.to, vertexCount()));
  }
  if (!(factor.fraction >= 0.0 && factor.fraction <= 1.0)) {
    throw std::invalid_argument("PoseGraph3d: factor fraction outside [0, 1]");
  }
  if (!symmetricPositiveDefinite<3>(factor.information) || !factor.measured.allFinite()) {
    throw std::invalid_argument(
        "PoseGraph3d: factor information is not symmetric positive definite");
  }
  positions_.push_back(factor);
}

void PoseGraph3d::addGravityFactor(const GravityFactor3d& factor) {
  if (!isVertex(factor.from, vertexCount()) || !isVertex(factor.to, vertexCount())) {
    throw std::invalid_argument(
        notAVertex("gravity factor vertex", std::max(factor.from, factor.to), vertexCount()));
  }
  if (!(factor.fraction >= 0.0 && factor.fraction <= 1.0)) {
    throw std::invalid_argument("PoseGraph3d: factor fraction outside [0, 1]");
  }
  if (!(factor.sigma > 0.0) || !(std::abs(factor.up_in_body.norm() - 1.0) < 1e-6)) {
    throw std::invalid_argument("PoseGraph3d: gravity factor sigma <= 0 or up not a unit vector");
  }
  gravities_.push_back(factor);
}

void PoseGraph3d::setVertex(int id, const Eigen::Isometry3d& pose) {
  if (!isVertex(id, vertexCount())) throw std::out_of_range(notAVertex("id", id, vertexCount()));
  translations_[static_cast<std::size_t>(id)] = pose.translation();
  rotations_[static_cast<std::size_t>(id)] = Eigen::Quaterniond(pose.rotation()).normalized();
}

Eigen::Isometry3d PoseGraph3d::vertex(int id) const {
  if (!isVertex(id, vertexCount())) throw std::out_of_range(notAVertex("id", id, vertexCount()));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotations_[static_cast<std::size_t>(id)].toRotationMatrix();
  pose.translation() = translations_[static_cast<std::size_t>(id)];
  return pose;
}

}  // namespace slamsim::core

namespace slamsim::core {
namespace {

using Translations = std::vector<Eigen::Vector3d>;
using Rotations = std::vector<Eigen::Quaterniond>;

double squaredPositionError(const PositionFactor3d& f, const Translations& p, const Rotations& q) {
  const auto a = static_cast<std::size_t>(f.from);
  const auto b = static_cast<std::size_t>(f.to);
  double residual[3];
  const PositionError3d error(f);
  error(p[a].data(), q[a].coeffs().data(), p[b].data(), q[b].coeffs().data(), residual);
  return residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2];
}

double squaredEdgeError(const RelativePoseEdge3d& e, const Translations& p, const Rotations& q) {
  const auto a = static_cast<std::size_t>(e.from);
  const auto b = static_cast<std::size_t>(e.to);
  Eigen::Matrix<double, 6, 1> residual;
  const RelativePoseError3d error(e);
  error(p[a].data(), q[a].coeffs().data(), p[b].data(), q[b].coeffs().data(), residual.data());
  return residual.squaredNorm();
}

double squaredGravityError(const GravityFactor3d& f, const Translations& p, const Rotations& q) {
  const auto a = static_cast<std::size_t>(f.from);
  const auto b = static_cast<std::size_t>(f.to);
  Eigen::Vector3d residual;
  const GravityError3d error(f);
  error(p[a].data(), q[a].coeffs().data(), p[b].data(), q[b].coeffs().data(), residual.data());
  return residual.squaredNorm();
}

// The graph's parts, for the functions below.
struct GraphTerms {
  const std::vector<RelativePoseEdge3d>& edges;
  const std::vector<PositionFactor3d>& positions;
  const std::vector<GravityFactor3d>& gravities;
  Translations& p;
  Rotations& q;
};

// Ceres' cost 0.5 * sum rho(s), `loss` on the position factors (nullptr: quadratic); fills
// `residuals` with each factor's chi2 and weight rho'(s) when given.
double evaluate(const GraphTerms& g, const ceres::LossFunction* loss,
                std::vector<PositionResidual>* residuals) {
  double cost = 0.0;
  for (const RelativePoseEdge3d& e : g.edges) cost += 0.5 * squaredEdgeError(e, g.p, g.q);
  for (const GravityFactor3d& f : g.gravities) cost += 0.5 * squaredGravityError(f, g.p, g.q);
  for (const PositionFactor3d& f : g.positions) {
    const double chi2 = squaredPositionError(f, g.p, g.q);
    double rho[3] = {chi2, 1.0, 0.0};
    if (loss != nullptr) loss->Evaluate(chi2, rho);
    cost += 0.5 * rho[0];
    if (residuals != nullptr) residuals->push_back({chi2, rho[1]});
  }
  return cost;
}

// The loss scales to solve with, in order: for graduated Cauchy from the largest whitened
// residual down to the target by a factor of 4 per stage (PoseGraph2d's schedule).
std::vector<double> lossScales(const PoseGraph3dOptions& options,
                               const std::vector<PositionFactor3d>& positions,
                               const Translations& p, const Rotations& q) {
  constexpr double kScaleStep = 4.0;
  const double target = options.position_loss_scale;
  if (options.position_loss != RobustLoss::kCauchy || !options.graduated_loss) return {target};
  double largest = 0.0;
  for (const PositionFactor3d& f : positions) {
    largest = std::max(largest, std::sqrt(squaredPositionError(f, p, q)));
  }
  std::vector<double> scales;
  for (double scale = largest; scale > target; scale /= kScaleStep) scales.push_back(scale);
  scales.push_back(target);
  return scales;
}

// A factor on vertices a and b, or on a alone when they are the same.
template <class Functor, int N, class Factor>
void addFactor(ceres::Problem& problem, const Factor& f, ceres::LossFunction* loss,
               const GraphTerms& g) {
  const auto a = static_cast<std::size_t>(f.from);
  const auto b = static_cast<std::size_t>(f.to);
  if (a == b) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Functor, N, 3, 4>(new Functor(f)),
                             loss, g.p[a].data(), g.q[a].coeffs().data());
  } else {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Functor, N, 3, 4, 3, 4>(new Functor(f)), loss,
        g.p[a].data(), g.q[a].coeffs().data(), g.p[b].data(), g.q[b].coeffs().data());
  }
}

// Every term of the graph, `position_loss` on the position factors; each quaternion on the
// manifold, the fixed vertex (if it takes part) constant.
void addResiduals(ceres::Problem& problem, const GraphTerms& g, ceres::LossFunction* position_loss,
                  ceres::Manifold* manifold, int fixed_vertex) {
  for (const RelativePoseEdge3d& e : g.edges) {
    const auto a = static_cast<std::size_t>(e.from);
    const auto b = static_cast<std::size_t>(e.to);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RelativePoseError3d, 6, 3, 4, 3, 4>(
                                 new RelativePoseError3d(e)),
                             nullptr, g.p[a].data(), g.q[a].coeffs().data(), g.p[b].data(),
                             g.q[b].coeffs().data());
  }
  for (const GravityFactor3d& f : g.gravities) addFactor<GravityError3d, 3>(problem, f, nullptr, g);
  for (const PositionFactor3d& f : g.positions) {
    addFactor<PositionError3d, 3>(problem, f, position_loss, g);
  }
  for (std::size_t i = 0; i < g.q.size(); ++i) {
    double* q = g.q[i].coeffs().data();
    if (!problem.HasParameterBlock(q)) continue;
    problem.SetManifold(q, manifold);
    if (static_cast<int>(i) == fixed_vertex) {
      problem.SetParameterBlockConstant(g.p[i].data());
      problem.SetParameterBlockConstant(q);
    }
  }
}

}  // namespace

PoseGraph3dSummary PoseGraph3d::optimize(const PoseGraph3dOptions& options) {
  if (options.fixed_vertex != -1 && !isVertex(options.fixed_vertex, vertexCount())) {
    throw std::invalid_argument(notAVertex("fixed_vertex", options.fixed_vertex, vertexCount()));
  }
  if (options.max_iterations < 0 || !(options.position_loss_scale > 0.0)) {
    throw std::invalid_argument("PoseGraph3d: max_iterations < 0 or loss scale not positive");
  }
  const GraphTerms terms{edges_, positions_, gravities_, translations_, rotations_};
  const std::unique_ptr<ceres::LossFunction> target_loss(
      makeLoss(options.position_loss, options.position_loss_scale));
  PoseGraph3dSummary summary;
  summary.initial_cost = evaluate(terms, target_loss.get(), nullptr);
  summary.converged = true;
  const std::vector<double> scales = lossScales(options, positions_, translations_, rotations_);
  ceres::EigenQuaternionManifold quaternion_manifold;
  for (std::size_t stage = 0; stage < scales.size(); ++stage) {
    const bool final_stage = stage + 1 == scales.size();
    const std::unique_ptr<ceres::LossFunction> loss(makeLoss(options.position_loss, scales[stage]));
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    addResiduals(problem, terms, loss.get(), &quaternion_manifold, options.fixed_vertex);
    if (problem.NumResidualBlocks() == 0) break;
    ceres::Solver::Summary solved;
    ceres::Solve(solverOptions(options.max_iterations, final_stage), &problem, &solved);
    summary.iterations += static_cast<int>(solved.iterations.size());
    if (final_stage) summary.converged = solved.termination_type == ceres::CONVERGENCE;
  }
  for (Eigen::Quaterniond& q : rotations_) q.normalize();
  summary.final_cost = evaluate(terms, target_loss.get(), &summary.positions);
  return summary;
}

}  // namespace slamsim::core
