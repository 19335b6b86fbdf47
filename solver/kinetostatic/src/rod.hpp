#pragma once
// One translator as a planar Kirchhoff rod: PJ rod, rigid tube, DJ rod (solver/MODELS.md §3), integrated from the
// slider with classical RK4. Plane coordinates: x along the bending direction e, y up; tangent (sin phi, -cos phi).
// Templated on the scalar so the same code gives values (double) and exact sensitivities (Dual).

#include <array>
#include <cmath>

#include "dual.hpp"

namespace contimo::kin {

struct RodParams {
  double joint_length = 0.0;   // L of the PJ and of the DJ [m]
  double tube_length = 0.0;    // D [m]
  double inv_stiffness = 0.0;  // 1 / K_b [1/(N m^2)]
  double rod_density = 0.0;    // [kg/m]
  double tube_mass = 0.0;      // [kg]
  int steps = 20;              // RK4 steps per joint
};

//! n: internal force of the distal part on the proximal part; m: bending moment (counter-clockwise in (x, y)).
template <class T>
struct RodState {
  T x, y, phi, nx, ny, m;
};

namespace detail {

//! sin and cos of a small angle d by their Taylor series (|d| <= 0.25: the first omitted terms are below
//! 1e-17); libm beyond. Cheaper than libm's sincos, which dominated the integration's cost.
inline void small_sincos(double d, double& s, double& c) {
  if (!(std::abs(d) <= 0.25)) {
    s = std::sin(d);
    c = std::cos(d);
    return;
  }
  const double d2 = d * d;
  s = d * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800))))));
  c = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 + d2 / 479001600)))));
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
// unit length; `sample(i, state)` sees every node. (s0[i], c0[i]): sin and cos of r[i].phi's value, in and out.
// Each stage angle is the step's start angle plus a small increment, so its sin and cos come from turning
// (s0, c0) (`turn`), not from libm: the same numbers to about an ulp at a fraction of the cost. Positions are the
// quadrature of the stage tangents, as in RK4 on x' = sin phi. The translators are independent; they advance
// stage by stage together because one translator's stages form a chain of dependent operations (latency-bound),
// and interleaving three such chains lets the processor overlap them.
template <int NL, class T, class Sample>
inline void integrate_joints(std::array<RodState<T>, NL>& r, std::array<double, NL>& s0, std::array<double, NL>& c0,
                             const RodParams& p, const std::array<T, NL>& fx, double fy, Sample&& sample) {
  const double h = p.joint_length / p.steps, h2 = 0.5 * h, h6 = h / 6.0, ik = p.inv_stiffness;
  for (int i = 0; i < NL; ++i) sample(i, r[i]);
  std::array<T, NL> s1, c1, s2, c2, s3, c3, s4, c4, p1, m1, p2, m2, p3, m3, p4, m4, a;
  double sv, cv;
  for (int k = 0; k < p.steps; ++k) {
    for (int i = 0; i < NL; ++i) {
      with_derivatives(r[i].phi, s0[i], c0[i], s1[i], c1[i]);
      rhs(s1[i], c1[i], r[i].nx, r[i].ny, r[i].m, ik, p1[i], m1[i]);
    }
    // n is linear in s (constant f), so its stage values are exact: n(s + t) = n(s) - t f.
    for (int i = 0; i < NL; ++i) {
      a[i] = h2 * p1[i];
      turn(s0[i], c0[i], value(a[i]), sv, cv);
      with_derivatives(r[i].phi + a[i], sv, cv, s2[i], c2[i]);
      rhs(s2[i], c2[i], r[i].nx - h2 * fx[i], r[i].ny - h2 * fy, r[i].m + h2 * m1[i], ik, p2[i], m2[i]);
    }
    for (int i = 0; i < NL; ++i) {
      a[i] = h2 * p2[i];
      turn(s0[i], c0[i], value(a[i]), sv, cv);
      with_derivatives(r[i].phi + a[i], sv, cv, s3[i], c3[i]);
      rhs(s3[i], c3[i], r[i].nx - h2 * fx[i], r[i].ny - h2 * fy, r[i].m + h2 * m2[i], ik, p3[i], m3[i]);
    }
    for (int i = 0; i < NL; ++i) {
      a[i] = h * p3[i];
      turn(s0[i], c0[i], value(a[i]), sv, cv);
      with_derivatives(r[i].phi + a[i], sv, cv, s4[i], c4[i]);
      rhs(s4[i], c4[i], r[i].nx - h * fx[i], r[i].ny - h * fy, r[i].m + h * m3[i], ik, p4[i], m4[i]);
    }
    for (int i = 0; i < NL; ++i) {
      RodState<T>& q = r[i];
      q.x = q.x + h6 * (s1[i] + 2.0 * (s2[i] + s3[i]) + s4[i]);
      q.y = q.y - h6 * (c1[i] + 2.0 * (c2[i] + c3[i]) + c4[i]);
      const T dphi = h6 * (p1[i] + 2.0 * (p2[i] + p3[i]) + p4[i]);
      q.phi = q.phi + dphi;
      turn(s0[i], c0[i], value(dphi), sv, cv);
      s0[i] = sv;
      c0[i] = cv;
      q.m = q.m + h6 * (m1[i] + 2.0 * (m2[i] + m3[i]) + m4[i]);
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
template <int NL, class T, class Sample>
inline void shoot(const RodParams& p, const std::array<T, NL>& n0x, const std::array<T, NL>& n0y,
                  const std::array<T, NL>& m0, const std::array<T, NL>& gx, double gy, std::array<RodState<T>, NL>& r,
                  std::array<T, NL>& phi_tube, Sample&& sample) {
  std::array<double, NL> s0, c0;
  std::array<T, NL> fx;
  for (int i = 0; i < NL; ++i) {
    r[i] = RodState<T>{T(0.0), T(0.0), T(0.0), n0x[i], n0y[i], m0[i]};
    s0[i] = 0.0;  // phi = 0 at the slider disk
    c0[i] = 1.0;
    fx[i] = p.rod_density * gx[i];
  }
  const double fy = p.rod_density * gy;
  detail::integrate_joints<NL>(r, s0, c0, p, fx, fy, sample);
  // Rigid tube along the PJ's end tangent, its weight W lumped at its midpoint: n jumps by -W, and the moment
  // balance of the tube about its start gives m_after = m_before - dp x n_after - dp/2 x W.
  const double wy = p.tube_mass * gy;
  for (int i = 0; i < NL; ++i) {
    RodState<T>& q = r[i];
    phi_tube[i] = q.phi;
    T s, c;
    detail::with_derivatives(q.phi, s0[i], c0[i], s, c);
    const T dpx = p.tube_length * s, dpy = -p.tube_length * c;
    const T wx = p.tube_mass * gx[i];
    q.nx = q.nx - wx;
    q.ny = q.ny - wy;
    q.m = q.m - (dpx * q.ny - dpy * q.nx) - 0.5 * (dpx * wy - dpy * wx);
    q.x = q.x + dpx;
    q.y = q.y + dpy;
  }
  detail::integrate_joints<NL>(r, s0, c0, p, fx, fy, sample);
}

}  // namespace contimo::kin
