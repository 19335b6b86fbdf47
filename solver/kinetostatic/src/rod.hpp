#pragma once
// One translator as a planar Kirchhoff rod: PJ rod, rigid tube, DJ rod (solver/MODELS.md §3), integrated from the
// slider with an explicit Runge-Kutta method (Butcher's RK6 by default, classical RK4 on request). Plane
// coordinates: x along the bending direction e, y up; tangent (sin phi, -cos phi).
// Templated on the scalar so the same code gives values (double) and exact sensitivities (Dual).

#include <array>
#include <cmath>

#include "contimo/kinetostatic.hpp"
#include "dual.hpp"

namespace contimo::kin {

struct RodParams {
  double joint_length = 0.0;   // L of the PJ and of the DJ [m]
  double tube_length = 0.0;    // D [m]
  double inv_stiffness = 0.0;  // 1 / K_b [1/(N m^2)]
  double rod_density = 0.0;    // [kg/m]
  double tube_mass = 0.0;      // [kg]
  int steps = 6;               // integration steps per joint
  Integrator method = Integrator::rk6;
};

//! n: internal force of the distal part on the proximal part; m: bending moment (counter-clockwise in (x, y)).
template <class T>
struct RodState {
  T x, y, phi, nx, ny, m;
};

//! Classical Runge-Kutta, order 4 (4 stages).
struct Rk4 {
  static constexpr int stages = 4;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double a[4][4] = {{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1.0, 0}};
  static constexpr double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
};

//! Butcher's explicit Runge-Kutta method of order 6 with 7 stages (J. C. Butcher, "On Runge-Kutta processes of
//! high order", J. Austral. Math. Soc. 4, 1964). Its order is checked by the test KinetostaticPhysics.
//! IntegratorOrders (error ratio ~64 per halving of the step).
struct Butcher6 {
  static constexpr int stages = 7;
  static constexpr double c[7] = {0.0, 1.0 / 3, 2.0 / 3, 1.0 / 3, 0.5, 0.5, 1.0};
  static constexpr double a[7][7] = {{0, 0, 0, 0, 0, 0, 0},
                                     {1.0 / 3, 0, 0, 0, 0, 0, 0},
                                     {0, 2.0 / 3, 0, 0, 0, 0, 0},
                                     {1.0 / 12, 1.0 / 3, -1.0 / 12, 0, 0, 0, 0},
                                     {-1.0 / 16, 9.0 / 8, -3.0 / 16, -3.0 / 8, 0, 0, 0},
                                     {0, 9.0 / 8, -3.0 / 8, -3.0 / 4, 0.5, 0, 0},
                                     {9.0 / 44, -9.0 / 11, 63.0 / 44, 18.0 / 11, 0, -16.0 / 11, 0}};
  static constexpr double b[7] = {11.0 / 120, 0, 27.0 / 40, 27.0 / 40, -4.0 / 15, -4.0 / 15, 11.0 / 120};
};

namespace detail {

//! sin and cos of a small angle d by their Taylor series (|d| <= 0.7: the first omitted terms are below
//! 1e-17); libm beyond. Cheaper than libm's sincos, which dominated the integration's cost. The polynomials in
//! q = d^2 are evaluated in Estrin's scheme (pairs, then pairs of pairs) rather than Horner's: the integration
//! waits for each stage's sine, and Estrin's dependency chain is about half as long.
inline void small_sincos(double d, double& s, double& c) {
  if (!(std::abs(d) <= 0.7)) {
    s = std::sin(d);
    c = std::cos(d);
    return;
  }
  // 1/k! for k = 2 .. 16, with the series' alternating signs.
  constexpr double f2 = -1.0 / 2, f3 = -1.0 / 6, f4 = 1.0 / 24, f5 = 1.0 / 120, f6 = -1.0 / 720, f7 = -1.0 / 5040,
                   f8 = 1.0 / 40320, f9 = 1.0 / 362880, f10 = -1.0 / 3628800, f11 = -1.0 / 39916800,
                   f12 = 1.0 / 479001600, f13 = 1.0 / 6227020800.0, f14 = -1.0 / 87178291200.0,
                   f15 = -1.0 / 1307674368000.0, f16 = 1.0 / 20922789888000.0;
  const double q = d * d, q2 = q * q, q4 = q2 * q2, q8 = q4 * q4;
  // sin d = d (1 + f3 q + f5 q^2 + ... + f15 q^7)
  const double sa = (1.0 + f3 * q) + q2 * (f5 + f7 * q), sb = (f9 + f11 * q) + q2 * (f13 + f15 * q);
  s = d * (sa + q4 * sb);
  // cos d = 1 + f2 q + f4 q^2 + ... + f16 q^8
  const double ca = (1.0 + f2 * q) + q2 * (f4 + f6 * q), cb = (f8 + f10 * q) + q2 * (f12 + f14 * q);
  c = (ca + q4 * cb) + q8 * f16;
}

//! The angle (s0, c0) turned by d: sin and cos of a + d from those of a, without evaluating sin(a + d).
inline void turn(double s0, double c0, double d, double& s, double& c) {
  double sd, cd;
  small_sincos(d, sd, cd);
  s = s0 * cd + c0 * sd;
  c = c0 * cd - s0 * sd;
}

//! sin and cos of the scalar `angle` whose value has sine sv and cosine cv: values given, derivatives (of a Dual)
//! by the chain rule.
inline void with_derivatives(const double&, double sv, double cv, double& s, double& c) {
  s = sv;
  c = cv;
}
template <int N>
inline void with_derivatives(const Dual<N>& angle, double sv, double cv, Dual<N>& s, Dual<N>& c) {
  s.v = sv;
  c.v = cv;
  for (int k = 0; k < N; ++k) {
    s.d[k] = cv * angle.d[k];
    c.d[k] = -sv * angle.d[k];
  }
}

// Kirchhoff rod: p' = (sin phi, -cos phi), phi' = m / K_b, n' = -f, m' = -(p' x n); s, c: sin and cos of phi.
template <class T>
inline void rhs(const T& s, const T& c, const T& nx, const T& ny, const T& m, double inv_kb, T& dphi, T& dm) {
  dphi = m * inv_kb;
  dm = -(s * ny + c * nx);
}

// One joint of length L for NL translators at once, each from state r[i] with distributed force (fx[i], fy) per
// unit length, by the explicit Runge-Kutta method M (a Butcher tableau, above); `sample(i, state)` sees every
// node. (s0[i], c0[i]): sin and cos of r[i].phi's value, in and out.
// - Each stage angle is the step's start angle plus an increment, so its sin and cos come from turning (s0, c0)
//   (`turn`), not from libm: the same numbers to about an ulp at a fraction of the cost.
// - n is linear in s (constant f), so its stage values are exact: n(s + t) = n(s) - t f; positions are the
//   quadrature of the stage tangents (x' = sin phi, y' = -cos phi depend on phi only).
// - The translators are independent; they advance stage by stage together because one translator's stages form a
//   chain of dependent operations (latency-bound), and interleaving three such chains lets the processor overlap
//   them.
template <class M, int NL, class T, class F, class Sample>
inline void integrate_joints(std::array<RodState<T>, NL>& r, std::array<double, NL>& s0, std::array<double, NL>& c0,
                             const RodParams& p, const std::array<F, NL>& fx, double fy, Sample&& sample) {
  constexpr int S = M::stages;
  const double h = p.joint_length / p.steps, ik = p.inv_stiffness;
  for (int i = 0; i < NL; ++i) sample(i, r[i]);
  // Stage values per stage and translator: sin, cos, phi' and m'.
  std::array<std::array<T, NL>, S> sn, cs, dp, dm;
  double sv, cv;
  for (int k = 0; k < p.steps; ++k) {
    for (int st = 0; st < S; ++st) {
      for (int i = 0; i < NL; ++i) {
        const RodState<T>& q = r[i];
        if (st == 0) {
          with_derivatives(q.phi, s0[i], c0[i], sn[0][i], cs[0][i]);
          rhs(sn[0][i], cs[0][i], q.nx, q.ny, q.m, ik, dp[0][i], dm[0][i]);
          continue;
        }
        // The stage's increments of phi and m: h sum_j a_sj k_j (zero coefficients skipped).
        T a_phi = T(0.0), a_m = T(0.0);
        bool first = true;
        for (int j = 0; j < st; ++j) {
          const double a = M::a[st][j];
          if (a == 0.0) continue;
          if (first) {
            a_phi = (h * a) * dp[j][i];
            a_m = (h * a) * dm[j][i];
            first = false;
          } else {
            a_phi = a_phi + (h * a) * dp[j][i];
            a_m = a_m + (h * a) * dm[j][i];
          }
        }
        turn(s0[i], c0[i], value(a_phi), sv, cv);
        with_derivatives(q.phi + a_phi, sv, cv, sn[st][i], cs[st][i]);
        const double t = M::c[st] * h;
        rhs(sn[st][i], cs[st][i], q.nx - t * fx[i], q.ny - t * fy, q.m + a_m, ik, dp[st][i], dm[st][i]);
      }
    }
    for (int i = 0; i < NL; ++i) {
      RodState<T>& q = r[i];
      T bx = (h * M::b[0]) * sn[0][i], by = (h * M::b[0]) * cs[0][i], bp = (h * M::b[0]) * dp[0][i],
        bm = (h * M::b[0]) * dm[0][i];
      for (int j = 1; j < S; ++j) {
        const double b = h * M::b[j];
        if (b == 0.0) continue;
        bx = bx + b * sn[j][i];
        by = by + b * cs[j][i];
        bp = bp + b * dp[j][i];
        bm = bm + b * dm[j][i];
      }
      q.x = q.x + bx;
      q.y = q.y - by;
      q.phi = q.phi + bp;
      turn(s0[i], c0[i], value(bp), sv, cv);
      s0[i] = sv;
      c0[i] = cv;
      q.m = q.m + bm;
      q.nx = q.nx - h * fx[i];
      q.ny = q.ny - h * fy;
      sample(i, q);
    }
  }
}

}  // namespace detail

//! Shoots NL translators from their bases (slider disk: p = 0, phi = 0) with base forces (n0x[i], n0y[i]) and
//! moments m0[i]; (gx[i], gy): the gravity vector's components in each bending plane [m/s^2]. Fills the tip states
//! r[i] and phi_tube[i], the tangent angle at the PJ end. `sample(i, state)` is called at each of the
//! 2 (steps + 1) nodes of translator i.
//! G: the type of gx, T or (when it has no derivatives, e.g. a fixed plane) double, which spares the dual
//! arithmetic of a constant.
template <int NL, class T, class G, class Sample>
inline void shoot(const RodParams& p, const std::array<T, NL>& n0x, const std::array<T, NL>& n0y,
                  const std::array<T, NL>& m0, const std::array<G, NL>& gx, double gy, std::array<RodState<T>, NL>& r,
                  std::array<T, NL>& phi_tube, Sample&& sample) {
  std::array<double, NL> s0, c0;
  std::array<G, NL> fx;
  for (int i = 0; i < NL; ++i) {
    r[i] = RodState<T>{T(0.0), T(0.0), T(0.0), n0x[i], n0y[i], m0[i]};
    s0[i] = 0.0;  // phi = 0 at the slider disk
    c0[i] = 1.0;
    fx[i] = p.rod_density * gx[i];
  }
  const double fy = p.rod_density * gy;
  auto integrate = [&](std::array<RodState<T>, NL>& rr, std::array<double, NL>& ss, std::array<double, NL>& cc,
                       const std::array<G, NL>& ff) {
    if (p.method == Integrator::rk4)
      detail::integrate_joints<Rk4, NL>(rr, ss, cc, p, ff, fy, sample);
    else
      detail::integrate_joints<Butcher6, NL>(rr, ss, cc, p, ff, fy, sample);
  };
  integrate(r, s0, c0, fx);
  // Rigid tube along the PJ's end tangent, its weight W lumped at its midpoint: n jumps by -W, and the moment
  // balance of the tube about its start gives m_after = m_before - dp x n_after - dp/2 x W.
  const double wy = p.tube_mass * gy;
  for (int i = 0; i < NL; ++i) {
    RodState<T>& q = r[i];
    phi_tube[i] = q.phi;
    T s, c;
    detail::with_derivatives(q.phi, s0[i], c0[i], s, c);
    const T dpx = p.tube_length * s, dpy = -p.tube_length * c;
    const G wx = p.tube_mass * gx[i];
    q.nx = q.nx - wx;
    q.ny = q.ny - wy;
    q.m = q.m - (dpx * q.ny - dpy * q.nx) - 0.5 * (dpx * wy - dpy * wx);
    q.x = q.x + dpx;
    q.y = q.y + dpy;
  }
  integrate(r, s0, c0, fx);
}

}  // namespace contimo::kin
