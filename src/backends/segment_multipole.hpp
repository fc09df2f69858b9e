#pragma once
// Cartesian multipole expansion of the velocity induced by a group of straight
// vortex segments, about a centre c, to second order: the far field of one
// tree-code cell (docs/theory.md, "Tree code"). The moment and velocity
// formulas are host/device functions on a flat array of kMultipoleMoments
// values, so that the cuda tree code (cuda/tree_biot_savart.cu) sums and
// evaluates exactly these (in double and in float), tested here on the CPU.
//
// A segment from a to b = a + l with circulation G is the vortex line
// y(s) = m + s l, s in [-1/2, 1/2], m its midpoint, and induces (the
// Biot–Savart law integrated along the line, whose closed form is Katz &
// Plotkin eq. 10.115)
//   u(x) = 1/(4 pi) sum_j alpha_j x INT G(x - y_j(s)) ds,  G(r) = r / |r|^3,
// alpha_j = G_j l_j (the vortex-element strength of Winckelmans & Leonard
// 1993, J. Comput. Phys. 109; the particles of Lindsay & Krasny 2001,
// J. Comput. Phys. 172, whose treecode expands the same kernel in Cartesian
// Taylor coefficients about the cell centre). With R = x - c and delta = y - c, Taylor's theorem
// gives
//   G(R - delta) = G(R) - (delta . grad) G(R) + 1/2 (delta . grad)^2 G(R) - ...
// and, integrating over each segment (exact for a straight line):
//   INT delta ds = d = m - c,   INT delta delta ds = d d + l l / 12.
// So the moments about c are
//   A     = sum alpha                       (order 0: total vorticity)
//   M_ab  = sum alpha_a d_b                 (order 1)
//   Q_abe = sum alpha_a (d_b d_e + l_b l_e / 12)   (order 2)
// and, with r = |R|, the derivatives of G worked out,
//   4 pi u = A x R / r^3                                          (order 0)
//          - w / r^3 + 3 (M R) x R / r^5,  w_c = eps_cab M_ab      (order 1)
//          - 3 v / r^5 + 15/2 (q x R) / r^7                        (order 2)
// with P_ap = Q_ape R_e, v_c = eps_cap P_ap, q_a = P_ap R_p and Q made
// traceless in (b, e): grad^2 G = 0 away from R = 0, so the trace of Q adds
// nothing, and dropping it removes the term in tr Q. The truncation error
// after order p is O(|alpha| rho^(p+1) / r^(p+3)) for segments within rho of c.
//
// The expansion is that of the singular law (K = 1): the tree code accepts a
// cell only where the target lies outside every segment's core, and the cores'
// effect there is bounded in docs/theory.md.
#include <array>
#include <cmath>

#include "rotornoise/backends/vortex_types.hpp"
#include "rotornoise/core/constants.hpp"
#include "rotornoise/core/host_device.hpp"
#include "rotornoise/core/vec3.hpp"

namespace rotornoise::backends {

/// Moments of one expansion, each divided by 4 pi: m[0 + a] = A_a,
/// m[3 + 3 a + b] = M_ab, m[12 + 6 a + k] = Q_a,k with k over
/// (xx, xy, xz, yy, yz, zz).
inline constexpr int kMultipoleMoments = 30;

/// Adds the moments of one segment of length vector l, midpoint d from the
/// centre and circulation / (4 pi) `scale` to m (raw Q: make traceless once
/// every segment has been added).
template <typename Real>
RN_HOST_DEVICE inline void add_segment_moments(Real* m, const Real (&l)[3], const Real (&d)[3],
                                               Real scale) {
  // INT delta_b delta_e ds = d_b d_e + l_b l_e / 12, the six (b <= e).
  Real s[6];
  int k = 0;
  for (int b = 0; b < 3; ++b) {
    for (int e = b; e < 3; ++e) {
      s[k++] = d[b] * d[e] + l[b] * l[e] / Real(12);
    }
  }
  for (int a = 0; a < 3; ++a) {
    const Real alpha = l[a] * scale;
    m[a] += alpha;
    for (int b = 0; b < 3; ++b) {
      m[3 + 3 * a + b] += alpha * d[b];
    }
    for (int n = 0; n < 6; ++n) {
      m[12 + 6 * a + n] += alpha * s[n];
    }
  }
}

/// Adds the raw moments `child` of a group about its centre, moved to a new
/// centre, to `m`; t = child centre - new centre. Exact algebra (equal to the
/// moments taken about the new centre up to round-off), since the moments are
/// polynomial in d: with d' = d + t,
///   A' = A,  M'_ab = M_ab + A_a t_b,
///   Q'_abe = Q_abe + M_ab t_e + M_ae t_b + A_a t_b t_e
/// (the l l / 12 part moves with Q). Both Q raw: the trace is removed once,
/// from the sum, by make_second_moment_traceless.
template <typename Real>
RN_HOST_DEVICE inline void add_translated_moments(Real* m, const Real* child, const Real (&t)[3]) {
  for (int a = 0; a < 3; ++a) {
    const Real alpha = child[a];
    const Real* first = child + 3 + 3 * a;  // M_a.
    m[a] += alpha;
    for (int b = 0; b < 3; ++b) {
      m[3 + 3 * a + b] += first[b] + alpha * t[b];
    }
    int n = 0;
    for (int b = 0; b < 3; ++b) {
      for (int e = b; e < 3; ++e, ++n) {
        m[12 + 6 * a + n] +=
            child[12 + 6 * a + n] + first[b] * t[e] + first[e] * t[b] + alpha * t[b] * t[e];
      }
    }
  }
}

/// Removes the trace of Q in (b, e), which induces nothing (grad^2 G = 0).
template <typename Real>
RN_HOST_DEVICE inline void make_second_moment_traceless(Real* m) {
  for (int a = 0; a < 3; ++a) {
    Real* q = m + 12 + 6 * a;
    const Real third_trace = (q[0] + q[3] + q[5]) / Real(3);
    q[0] -= third_trace;
    q[3] -= third_trace;
    q[5] -= third_trace;
  }
}

/// Velocity at R = x - c of the moments `m` truncated after order `Order`
/// (0, 1 or 2); valid for |R| larger than the group's radius, singular at 0.
template <int Order, typename Real>
RN_HOST_DEVICE inline void expansion_velocity(const Real* m, Real rx, Real ry, Real rz,
                                              Real (&u)[3]) {
  static_assert(Order >= 0 && Order <= 2);
  using std::sqrt;
  const Real r2 = rx * rx + ry * ry + rz * rz;
  const Real inv_r = Real(1) / sqrt(r2);
  const Real inv_r2 = inv_r * inv_r;
  const Real inv_r3 = inv_r * inv_r2;
  // Order 0: A x R / r^3.
  Real ux = (m[1] * rz - m[2] * ry) * inv_r3;
  Real uy = (m[2] * rx - m[0] * rz) * inv_r3;
  Real uz = (m[0] * ry - m[1] * rx) * inv_r3;
  if constexpr (Order >= 1) {
    // Order 1: -w / r^3 + 3 (M R) x R / r^5.
    const Real* f = m + 3;
    const Real wx = f[5] - f[7];  // M_yz - M_zy
    const Real wy = f[6] - f[2];  // M_zx - M_xz
    const Real wz = f[1] - f[3];  // M_xy - M_yx
    const Real mx = f[0] * rx + f[1] * ry + f[2] * rz;
    const Real my = f[3] * rx + f[4] * ry + f[5] * rz;
    const Real mz = f[6] * rx + f[7] * ry + f[8] * rz;
    const Real inv_r5_3 = Real(3) * inv_r3 * inv_r2;
    ux += -wx * inv_r3 + (my * rz - mz * ry) * inv_r5_3;
    uy += -wy * inv_r3 + (mz * rx - mx * rz) * inv_r5_3;
    uz += -wz * inv_r3 + (mx * ry - my * rx) * inv_r5_3;
  }
  if constexpr (Order >= 2) {
    // Order 2: -3 v / r^5 + 15/2 (q x R) / r^7, P_ap = Q_ape R_e.
    Real p[9];
    for (int a = 0; a < 3; ++a) {
      const Real* q = m + 12 + 6 * a;
      p[3 * a + 0] = q[0] * rx + q[1] * ry + q[2] * rz;
      p[3 * a + 1] = q[1] * rx + q[3] * ry + q[4] * rz;
      p[3 * a + 2] = q[2] * rx + q[4] * ry + q[5] * rz;
    }
    const Real vx = p[5] - p[7];
    const Real vy = p[6] - p[2];
    const Real vz = p[1] - p[3];
    const Real qx = p[0] * rx + p[1] * ry + p[2] * rz;
    const Real qy = p[3] * rx + p[4] * ry + p[5] * rz;
    const Real qz = p[6] * rx + p[7] * ry + p[8] * rz;
    const Real inv_r5 = inv_r3 * inv_r2;
    const Real inv_r7 = inv_r5 * inv_r2;
    ux += Real(-3) * vx * inv_r5 + Real(7.5) * (qy * rz - qz * ry) * inv_r7;
    uy += Real(-3) * vy * inv_r5 + Real(7.5) * (qz * rx - qx * rz) * inv_r7;
    uz += Real(-3) * vz * inv_r5 + Real(7.5) * (qx * ry - qy * rx) * inv_r7;
  }
  u[0] = ux;
  u[1] = uy;
  u[2] = uz;
}

namespace cpu {

/// The moments of a group of segments about `centre` (kMultipoleMoments layout).
struct SegmentMultipole {
  Vec3 centre;
  std::array<double, kMultipoleMoments> moments{};

  explicit SegmentMultipole(const Vec3& c = {}) : centre(c) {}

  /// Adds one segment's moments (raw Q: call make_second_moment_traceless()
  /// once every segment has been added).
  void add(const VortexSegment& segment) {
    const Vec3 l = segment.end - segment.start;
    const Vec3 d = (segment.start + segment.end) * 0.5 - centre;
    const double lv[3] = {l.x, l.y, l.z};
    const double dv[3] = {d.x, d.y, d.z};
    add_segment_moments(moments.data(), lv, dv, segment.circulation / (4.0 * pi));
  }

  void make_second_moment_traceless() { backends::make_second_moment_traceless(moments.data()); }

  /// Velocity at `target` of the expansion truncated after order `Order`.
  template <int Order>
  Vec3 velocity(const Vec3& target) const {
    double u[3];
    expansion_velocity<Order>(moments.data(), target.x - centre.x, target.y - centre.y,
                              target.z - centre.z, u);
    return {u[0], u[1], u[2]};
  }

  /// velocity<Order> with the order chosen at run time (tests, one-off calls).
  Vec3 velocity(const Vec3& target, int order) const {
    switch (order) {
      case 0:
        return velocity<0>(target);
      case 1:
        return velocity<1>(target);
      default:
        return velocity<2>(target);
    }
  }
};

}  // namespace cpu
}  // namespace rotornoise::backends
