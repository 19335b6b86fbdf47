#pragma once
// All roots of a scalar function of one angle on an interval: a cheap precomputed grid brackets them,
// safeguarded Newton refines them. Used by both robots' per-chain IK, where every root is a branch.

#include <cmath>

namespace contimo {

//! Newton's method kept inside the bracket [lo, hi] (f changes sign there), bisecting when it would leave it.
//! `f(t, &df)` returns f(t) and sets df = f'(t).
template <class F>
double refine_root(F&& f, double lo, double hi, double f_lo, int* iterations) {
  double t = lo, df = 0.0;
  double f_hi = f(hi, &df);
  t = (f_hi != f_lo) ? lo - f_lo * (hi - lo) / (f_hi - f_lo) : 0.5 * (lo + hi);  // secant start
  for (int it = 0; it < 60; ++it) {
    if (iterations) ++*iterations;
    const double ft = f(t, &df);
    if (ft == 0.0) return t;
    if ((ft < 0.0) == (f_lo < 0.0)) {
      lo = t;
      f_lo = ft;
    } else {
      hi = t;
    }
    double next = t - ft / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) < 1e-15) return next;
    t = next;
  }
  return t;
}

//! Roots of f on [t0, t1], bracketed on the uniform grid of `cells` cells whose values `grid(k)` are cheap.
//! Two roots inside one pair of cells (near a tangency, the workspace boundary) show up as an extremum of
//! the grid values that a parabola through them says may cross zero; a golden-section search decides.
//! Writes at most `max_roots` roots in increasing order and returns their count.
template <class Grid, class F>
int scan_roots(double t0, double t1, int cells, Grid&& grid, F&& f, double* roots, int max_roots, int* iterations) {
  const double dt = (t1 - t0) / cells;
  auto at = [&](int k) { return t0 + dt * k; };
  auto value = [&](double t) {
    double d;
    return f(t, &d);
  };
  int n = 0;
  double g0 = 0.0, g1 = grid(0);
  bool root_in_last_cell = true;  // no extremum test before two cells were seen
  if (g1 == 0.0 && n < max_roots) roots[n++] = t0;
  for (int k = 1; k <= cells && n < max_roots; ++k) {
    const double g2 = grid(k);
    bool root_here = false;
    if (g2 == 0.0) {
      roots[n++] = at(k);
      root_here = true;
    } else if (g1 != 0.0 && (g1 < 0.0) != (g2 < 0.0)) {
      roots[n++] = refine_root(f, at(k - 1), at(k), g1, iterations);
      root_here = true;
    } else if (!root_in_last_cell && (g1 - g0) * (g2 - g1) < 0.0) {
      // g1 is a grid extremum; does the function cross zero near it?
      const double curvature = g0 - 2.0 * g1 + g2;
      const double vertex = g1 - (g2 - g0) * (g2 - g0) / (8.0 * curvature);
      const bool towards_zero = (g1 > 0.0) == (curvature > 0.0);
      if (towards_zero && ((vertex < 0.0) != (g1 < 0.0) || std::abs(vertex) < 0.5 * std::abs(g1))) {
        const double sign = g1 > 0.0 ? 1.0 : -1.0;  // minimise sign * f
        double a = at(k - 2), b = at(k);
        const double r = 0.6180339887498949;
        double c = b - r * (b - a), d = a + r * (b - a), fc = sign * value(c), fd = sign * value(d);
        for (int it = 0; it < 80 && b - a > 1e-13; ++it) {
          if (fc < fd) {
            b = d; d = c; fd = fc; c = b - r * (b - a); fc = sign * value(c);
          } else {
            a = c; c = d; fc = fd; d = a + r * (b - a); fd = sign * value(d);
          }
        }
        const double tm = 0.5 * (a + b), fm = value(tm);
        if ((fm < 0.0) != (g1 < 0.0) && n + 2 <= max_roots) {
          roots[n++] = refine_root(f, at(k - 2), tm, sign * std::abs(g0), iterations);
          roots[n++] = refine_root(f, tm, at(k), fm, iterations);
          root_here = true;
        }
      }
    }
    root_in_last_cell = root_here;
    g0 = g1;
    g1 = g2;
  }
  return n;
}

}  // namespace contimo
