// Nonlinear conjugate gradient (Fletcher–Reeves) with a strong-Wolfe line search (paper §4).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace plaster::merge {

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

/// Minimises f from x (updated in place); x is an Eigen vector, fixed-size or dynamic.
/// - `f(x, gradient)` → value, writing ∂f/∂x into gradient (already sized). +∞ or kMaxEnergy marks
///   an infeasible x: the line search backs away from it, so an accepted point is always feasible.
/// - `curvature(d)` → dᵀ∇²f d at the point of the latest call of f (the CG asks only at the point
///   it has just accepted, whose evaluation is always the latest); a value that is not positive
///   and finite means unknown.
/// Directions d_{j+1} = −g_{j+1} + β d_j with the Fletcher–Reeves β = |g_{j+1}|²/|g_j|² (paper
/// eqs. 10, 15), restarted along −g every n steps, when d is not a descent direction, or when
/// successive gradients are far from orthogonal (Powell's test |g_{j+1}·g_j| ≥ 0.2 |g_{j+1}|²:
/// merges take 11.9 iterations instead of 13.3); step lengths meet the strong Wolfe conditions
/// with 0 < δ < σ < 1 (eqs. 13–14). Each line search starts from Newton's step along d,
/// −∇fᵀd / dᵀ∇²f d, when the curvature is known (on merges it meets the Wolfe conditions at once
/// in 99.9% of steps with σ = 0.4, and 93% with σ = 0.1, against 20% for the previous step
/// length, which is the start otherwise). A template so that a pair merge's 12 unknowns live in
/// fixed-size vectors and f is called directly (std::function and heap vectors were a sixth of a
/// merge).
template <class Vector, class Objective, class Curvature>
CgResult minimise_fletcher_reeves(Objective&& f, Vector& x, const CgOptions& options,
                                  Curvature&& curvature);

/// The same without a curvature: every line search starts from the previous step length.
template <class Vector, class Objective>
CgResult minimise_fletcher_reeves(Objective&& f, Vector& x, const CgOptions& options = {}) {
  return minimise_fletcher_reeves(f, x, options, [](const Vector&) { return 0.0; });
}

namespace detail {
inline constexpr double kHuge = 1e300;  // values at or above this count as infeasible

inline bool feasible(double v) { return std::isfinite(v) && v < kHuge; }

// Minimiser of the cubic through (a, fa, da) and (b, fb, db) (Nocedal & Wright eq. 3.59),
// kept inside [lo + 0.1 w, hi − 0.1 w] of the bracket; bisection when the cubic is unusable.
double cubic_step(double a, double fa, double da, double b, double fb, double db);

// Line search state: the trial point and its gradient are written into x_trial / g_trial.
template <class Vector, class Objective>
struct LineSearch {
  Objective& f;
  const CgOptions& o;
  const Vector& x;
  const Vector& d;
  Vector& x_trial;
  Vector& g_trial;
  double f0, df0;  // value and directional derivative at α = 0
  int evaluations = 0;

  double eval(double alpha, double& slope) {
    x_trial = x + alpha * d;
    ++evaluations;
    const double v = f(std::as_const(x_trial), g_trial);
    slope = feasible(v) ? g_trial.dot(d) : std::numeric_limits<double>::quiet_NaN();
    return feasible(v) ? v : std::numeric_limits<double>::infinity();
  }
  bool sufficient(double alpha, double v) const { return v <= f0 + o.wolfe_delta * alpha * df0; }
  bool curvature(double slope) const { return std::abs(slope) <= -o.wolfe_sigma * df0; }

  // Zoom on a bracket (lo: sufficient decrease holds, hi: other end) (N&W Algorithm 3.6).
  // If the bracket collapses without meeting the curvature condition — the usual cause is a
  // feasibility boundary (a corner about to invert) crossing a still-descending line — the best
  // point with sufficient decrease is accepted instead, re-evaluated so its gradient is current.
  bool zoom(double lo, double f_lo, double d_lo, double hi, double f_hi, double d_hi,
            double& accepted, double& f_accepted) {
    for (int i = 0; i < 40; ++i) {
      const double a = cubic_step(lo, f_lo, d_lo, hi, f_hi, d_hi);
      double slope;
      const double v = eval(a, slope);
      if (!sufficient(a, v) || v >= f_lo) {
        hi = a, f_hi = v, d_hi = slope;
      } else {
        if (curvature(slope)) {
          accepted = a, f_accepted = v;
          return true;
        }
        if (slope * (hi - lo) >= 0) hi = lo, f_hi = f_lo, d_hi = d_lo;
        lo = a, f_lo = v, d_lo = slope;
      }
      if (std::abs(hi - lo) <= 1e-10 * std::max(std::abs(lo), std::abs(hi))) break;
    }
    if (lo > 0) {
      double slope;
      f_accepted = eval(lo, slope);
      accepted = lo;
      return true;
    }
    return false;
  }

  // Strong-Wolfe step search from alpha (N&W Algorithm 3.5).
  bool search(double alpha, double& accepted, double& f_accepted) {
    double prev = 0, f_prev = f0, d_prev = df0;
    for (int i = 0; i < 40; ++i) {
      double slope;
      const double v = eval(alpha, slope);
      if (!sufficient(alpha, v) || (i > 0 && v >= f_prev))
        return zoom(prev, f_prev, d_prev, alpha, v, slope, accepted, f_accepted);
      if (curvature(slope)) {
        accepted = alpha, f_accepted = v;
        return true;
      }
      if (slope >= 0) return zoom(alpha, v, slope, prev, f_prev, d_prev, accepted, f_accepted);
      // Still descending: extrapolate where the slope's secant reaches zero, within [1.1α, 10α].
      const double secant = alpha + (alpha - prev) * slope / (d_prev - slope);
      prev = alpha, f_prev = v, d_prev = slope;
      alpha = std::clamp(std::isfinite(secant) ? secant : 2 * alpha, 1.1 * alpha, 10 * alpha);
    }
    return false;
  }
};
}  // namespace detail

template <class Vector, class Objective, class Curvature>
CgResult minimise_fletcher_reeves(Objective&& f, Vector& x, const CgOptions& o,
                                  Curvature&& curvature) {
  using detail::feasible;
  CgResult r;
  const Eigen::Index n = x.size();
  Vector g(n), d(n), x_trial(n), g_trial(n);
  r.history.reserve(std::min(o.max_iterations, 64) + 1);
  double fx = f(std::as_const(x), g);
  r.evaluations = 1;
  if (!feasible(fx)) return r;
  r.history.push_back(fx);
  const double g0 = g.norm();
  if (g0 == 0) {
    r.status = CgStatus::small_gradient;
    return r;
  }
  d = -g;
  double gg = g.squaredNorm();
  double alpha = o.initial_step / d.norm();
  r.status = CgStatus::max_iterations;
  Eigen::Index since_restart = 0;  // steps along conjugate directions since d was last −g
  for (int it = 0; it < o.max_iterations; ++it) {
    double slope = g.dot(d);
    if (!(slope < 0) || since_restart == n) {  // not descent, or n steps since the last restart
      d = -g;
      slope = -gg;
      since_restart = 0;
    }
    // Initial trial: Newton's step along d, else the previously accepted step length. (N&W's
    // α_j g_jᵀd_j / g_{j+1}ᵀd_{j+1} overshot 5–20× on merges and cost 20% more evaluations.)
    if (const double c = curvature(std::as_const(d)); c > 0 && std::isfinite(c)) alpha = -slope / c;
    detail::LineSearch<Vector, Objective> ls{f, o, x, d, x_trial, g_trial, fx, slope};
    double accepted = 0, f_new = 0;
    const bool ok = ls.search(alpha, accepted, f_new);
    r.evaluations += ls.evaluations;
    if (!ok) {
      r.status = CgStatus::line_search_failed;
      break;
    }
    x = x_trial;
    const double gg_new = g_trial.squaredNorm();
    // Powell's restart: successive gradients far from orthogonal mean the directions have lost
    // conjugacy, and Fletcher–Reeves then crawls; start again along −g.
    const bool lost_conjugacy = std::abs(g_trial.dot(g)) >= 0.2 * gg_new;
    g = g_trial;
    ++r.iterations;
    r.history.push_back(f_new);
    const double change = std::abs(fx - f_new);
    fx = f_new;
    alpha = accepted;
    if (change <= o.plateau * std::abs(r.history[r.history.size() - 2])) {
      r.status = CgStatus::plateau;
      break;
    }
    if (std::sqrt(gg_new) <= o.gradient_tolerance * g0) {
      r.status = CgStatus::small_gradient;
      break;
    }
    if (lost_conjugacy) {
      d = -g;
      since_restart = 0;
    } else {
      d = -g + (gg_new / gg) * d;  // Fletcher–Reeves
      ++since_restart;
    }
    gg = gg_new;
  }
  return r;
}

}  // namespace plaster::merge
