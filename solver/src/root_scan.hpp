#pragma once
// All roots of a scalar function of one angle on an interval: a cheap precomputed grid brackets them,
// safeguarded Newton refines them. Used by both robots' per-chain IK, where every root is a branch.

#include <cmath>

namespace contimo {

//! Newton's method kept inside the bracket [lo, hi] (f changes sign there), bisecting when it would leave it.
//! `f(t, &df)` returns f(t) and sets df = f'(t).
//! `f_lo`, `f_hi` are f at the bracket ends (the grid knows them), which gives a secant start.
template <class F>
double refine_root(F&& f, double lo, double hi, double f_lo, double f_hi, int* iterations) {
  double df = 0.0;
  double t = (f_hi != f_lo) ? lo - f_lo * (hi - lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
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
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    } else if (std::abs(next - t) < 1e-9) {
      return next;  // quadratic convergence: this Newton step leaves an error of order 1e-18
    }
    t = next;
  }
  return t;
}

//! Roots of f on [t0, t1], bracketed on the uniform grid of `cells` cells whose values `grid(k)` are cheap.
//! Two roots inside one pair of cells (near a tangency, the workspace boundary) show up as an extremum of
//! the grid values that a parabola through them says may cross zero; a search for the extremum decides.
//! Writes at most `max_roots` roots in increasing order and returns their count.
//! `wanted(lo, hi)` (optional) says whether a root bracketed in [lo, hi] is needed: one that is not is counted
//! and written as NaN without refining it, so the roots that are refined are exactly those of a scan without it.
struct AllRoots {
  bool operator()(double, double) const { return true; }
};
template <class Grid, class F, class Wanted = AllRoots>
int scan_roots(double t0, double t1, int cells, Grid&& grid, F&& f, double* roots, int max_roots, int* iterations,
               Wanted&& wanted = Wanted{}) {
  const double dt = (t1 - t0) / cells;
  auto at = [&](int k) { return t0 + dt * k; };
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
      roots[n++] = wanted(at(k - 1), at(k)) ? refine_root(f, at(k - 1), at(k), g1, g2, iterations) : std::nan("");
      root_here = true;
    } else if (!root_in_last_cell && (g1 - g0) * (g2 - g1) < 0.0) {
      // g1 is a grid extremum; does the function cross zero near it?
      const double curvature = g0 - 2.0 * g1 + g2;
      const double vertex = g1 - (g2 - g0) * (g2 - g0) / (8.0 * curvature);
      const bool towards_zero = (g1 > 0.0) == (curvature > 0.0);
      if (towards_zero && ((vertex < 0.0) != (g1 < 0.0) || std::abs(vertex) < 0.5 * std::abs(g1))) {
        // The extremum is where f' changes sign in [t_{k-2}, t_k]: regula falsi (Illinois) on f'.
        double a = at(k - 2), b = at(k), da = 0.0, db = 0.0;
        f(a, &da);
        f(b, &db);
        double tm = 0.5 * (a + b), fm = g1;
        if ((da < 0.0) != (db < 0.0)) {
          int side = 0;
          for (int it = 0; it < 40 && b - a > 1e-7; ++it) {  // the value at the extremum is then exact to ~f'' 1e-14
            tm = (a * db - b * da) / (db - da);
            double dm = 0.0;
            fm = f(tm, &dm);
            if (iterations) ++*iterations;
            if ((fm < 0.0) != (g1 < 0.0) || dm == 0.0) break;  // crossed zero already: a pair is bracketed
            if ((dm < 0.0) == (da < 0.0)) {
              a = tm; da = dm;
              if (side == -1) db *= 0.5;
              side = -1;
            } else {
              b = tm; db = dm;
              if (side == 1) da *= 0.5;
              side = 1;
            }
          }
        }
        if ((fm < 0.0) != (g1 < 0.0) && n + 2 <= max_roots) {
          const bool want = wanted(at(k - 2), at(k));
          roots[n++] = want ? refine_root(f, at(k - 2), tm, g0, fm, iterations) : std::nan("");
          roots[n++] = want ? refine_root(f, tm, at(k), fm, g2, iterations) : std::nan("");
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

//! Warm start: the roots nearest `t_seed` on each side, found by widening a window of grid cells around it
//! (stopping once the nearer side's root is closer than the other side's frontier). Returns 0, 1 or 2 roots;
//! 0 means none was bracketed and the caller should scan the whole interval.
template <class Grid, class F>
int scan_roots_near(double t0, double t1, int cells, Grid&& grid, F&& f, double t_seed, double* roots,
                    int* iterations) {
  const double dt = (t1 - t0) / cells;
  auto at = [&](int k) { return t0 + dt * k; };
  int k0 = static_cast<int>(std::floor((t_seed - t0) / dt));
  k0 = k0 < 0 ? 0 : (k0 >= cells ? cells - 1 : k0);
  // Cell [lo, lo+1] on the left frontier, [hi, hi+1] on the right; start with the seed's own cell.
  int lo = k0, hi = k0 + 1;
  double g_lo = grid(lo), g_hi = grid(hi);
  double left = 0.0, right = 0.0;
  bool have_left = false, have_right = false;
  if (g_lo == 0.0 || g_hi == 0.0 || (g_lo < 0.0) != (g_hi < 0.0)) {
    roots[0] = g_lo == 0.0 ? at(lo) : (g_hi == 0.0 ? at(hi) : refine_root(f, at(lo), at(hi), g_lo, g_hi, iterations));
    return 1;
  }
  while (!(have_left && have_right)) {
    const bool can_left = !have_left && lo > 0, can_right = !have_right && hi < cells;
    if (!can_left && !can_right) break;
    if (have_left && t_seed - left <= at(hi) - t_seed) break;    // right frontier already farther
    if (have_right && right - t_seed <= t_seed - at(lo)) break;  // left frontier already farther
    if (can_left && (!can_right || t_seed - at(lo) <= at(hi) - t_seed)) {
      const double g = grid(lo - 1);
      if (g == 0.0 || (g < 0.0) != (g_lo < 0.0)) {
        left = g == 0.0 ? at(lo - 1) : refine_root(f, at(lo - 1), at(lo), g, g_lo, iterations);
        have_left = true;
      }
      g_lo = g;
      --lo;
    } else {
      const double g = grid(hi + 1);
      if (g == 0.0 || (g < 0.0) != (g_hi < 0.0)) {
        right = g == 0.0 ? at(hi + 1) : refine_root(f, at(hi), at(hi + 1), g_hi, g, iterations);
        have_right = true;
      }
      g_hi = g;
      ++hi;
    }
  }
  int n = 0;
  if (have_left) roots[n++] = left;
  if (have_right) roots[n++] = right;
  return n;
}

}  // namespace contimo
