// Nonlinear conjugate gradient (Fletcher–Reeves) with a strong-Wolfe line search (paper §4).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace plaster::merge {

/// f(x, gradient) → value; writes ∂f/∂x into gradient (already sized). +∞ or kMaxEnergy marks an
/// infeasible x: the line search backs away from it, so an accepted point is always feasible.
using Objective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

/// dᵀ ∇²f d at the last point where the objective was evaluated (the CG asks for it only at the
/// point it has just accepted, whose evaluation is always the latest).
using Curvature = std::function<double(const Eigen::VectorXd& d)>;

struct CgOptions {
  int max_iterations = 500;
  double plateau = 1e-9;             ///< stop when |f_new − f_old| ≤ plateau · |f_old|
  double gradient_tolerance = 1e-8;  ///< stop when |g| ≤ gradient_tolerance · |g_0|
  double wolfe_delta = 1e-4;         ///< sufficient decrease δ (paper eq. 14), 0 < δ < σ
  double wolfe_sigma = 0.4;          ///< curvature σ < ½ keeps Fletcher–Reeves directions descent
  double initial_step = 1.0;         ///< length of the first trial step along the first direction
};

enum class CgStatus {
  plateau,             ///< relative energy change below CgOptions::plateau
  small_gradient,      ///< gradient norm below CgOptions::gradient_tolerance of the initial one
  max_iterations,      ///< ran out of iterations
  line_search_failed,  ///< no step met the Wolfe conditions (x is the last accepted point)
  infeasible_start,    ///< f(x0) was infeasible; x unchanged
};

/// True for the statuses that mean a true plateau was reached.
inline bool converged(CgStatus s) { return s == CgStatus::plateau || s == CgStatus::small_gradient; }

const char* to_string(CgStatus s);

struct CgResult {
  CgStatus status = CgStatus::infeasible_start;
  int iterations = 0;           ///< accepted steps
  int evaluations = 0;          ///< calls of the objective
  std::vector<double> history;  ///< f at x0 and after every accepted step
};

/// Minimises f from x (updated in place). Directions d_{j+1} = −g_{j+1} + β d_j with the
/// Fletcher–Reeves β = |g_{j+1}|²/|g_j|² (paper eqs. 10, 15), restarted along −g every n steps,
/// when d is not a descent direction, or when successive gradients are far from orthogonal
/// (Powell's test |g_{j+1}·g_j| ≥ 0.2 |g_{j+1}|²: merges take 11.9 iterations instead of 13.3); step lengths meet the strong Wolfe conditions with
/// 0 < δ < σ < 1 (eqs. 13–14). Each line search starts from Newton's step along d,
/// −∇fᵀd / dᵀ∇²f d, when `curvature` is given and positive (on merges it meets the Wolfe
/// conditions at once in 99.9% of steps with σ = 0.4, and 93% with σ = 0.1, against 20% for the
/// previous step length, which is the start otherwise). Buffers are allocated once.
CgResult minimise_fletcher_reeves(const Objective& f, Eigen::VectorXd& x,
                                  const CgOptions& options = {}, const Curvature& curvature = {});

}  // namespace plaster::merge
