#pragma once
// The segment-target interaction of the cuda Biot-Savart kernels (the direct
// sum, biot_savart.cu, and the tree code's leaves, tree_biot_savart.cu) and
// the float layout of the segments that it reads. Device code: included by
// .cu files only. Precision: see backend.hpp.
//
// Interaction (segment a -> b, r0 = b - a, target p, r1 = p - a, r2 = r1 - r0,
// c = r0 x r1 = r1 x r2, Katz & Plotkin eq. 10.115 with a core, paper eqs. 5-6):
//   v = Gamma/(4 pi) c (1/|r1| + 1/|r2|) E F,   E = |r1||r2| - r1.r2,
// where F = (K/h^2)/|r0|^2 is a function of |c|^2 = h^2 |r0|^2 (Vatistas n = 2:
// F = 1/sqrt(P + |c|^4), P = rc^4 |r0|^4; singular law: P ~ 0). E is taken
// without cancellation: E = |c|^2 / D for r1.r2 > 0, else E = D, with
// D = |r1||r2| + |r1.r2|. Working with |c|^2 rather than h^2 saves one
// multiplication per interaction; its range (P = (rc |r0|)^4 and |c|^4 normal
// floats) covers metres to kilometres; a core with (rc |r0|)^4 below the
// float range is treated as singular, as a core parameter off the float
// range was before.
//
// Degenerate cases without branches: |r1|^2 and |r2|^2 get 1e-30 added (a
// target within 1e-15 of an endpoint), so every factor stays finite and a
// target at an endpoint gets c = 0 (at a) or c = the rounding of r0 x r0 (at
// b), a velocity of at most 2^-24 Gamma |r0| / (4 pi rc^2): within the
// position term of the tests' tolerance, as rounding the target would be.
// Zero-length and zero-circulation segments get Gamma = 0. Only singular
// segments need a mask (zero on their axis); shared-memory tiles without one
// skip it.
#include <cfloat>
#include <cmath>

#include "backend.hpp"
#include "rotornoise/core/constants.hpp"

namespace rotornoise::backends::cuda {
// Internal linkage: every .cu file that includes this has its own copy of
// the kernel (separable compilation is off).
namespace {

/// Added to |r1|^2 and |r2|^2 (see the top of this file).
constexpr float kTinySquare = 1e-30f;

// Single MUFU instructions. Without -ftz the library's rsqrtf and __fdividef
// add range fix-ups for denormal inputs, which the added kTinySquare and the
// core parameter's lower bound make unnecessary. Max error: 2 ulp (PTX ISA).
__device__ __forceinline__ float rsqrt_approx(float x) {
  float y;
  asm("rsqrt.approx.ftz.f32 %0, %1;" : "=f"(y) : "f"(x));
  return y;
}
__device__ __forceinline__ float rcp_approx(float x) {
  float y;
  asm("rcp.approx.ftz.f32 %0, %1;" : "=f"(y) : "f"(x));
  return y;
}

/// F = (K/h^2) / |r0|^2 as a function of |c|^2 (see the top of this file),
/// `parameter` as prepare_segments sets it.
template <VortexCoreModel Core>
__device__ __forceinline__ float core_factor(float c_squared, float parameter) {
  if constexpr (Core == VortexCoreModel::vatistas) {
    return rsqrt_approx(fmaf(c_squared, c_squared, parameter));  // P = rc^4 |r0|^4
  } else if constexpr (Core == VortexCoreModel::rankine) {
    return rcp_approx(fmaxf(c_squared, parameter));  // P = rc^2 |r0|^2
  } else {
    // Lamb-Oseen, P = alpha / (rc^2 |r0|^2), x = alpha h^2 / rc^2:
    // -expm1(-x) / |c|^2, and P (1 - x/2) for small x where |c|^2 may be tiny
    // (relative error x^2 / 6). P = +inf for a singular segment: 1 / |c|^2.
    const float x = parameter * c_squared;
    return x > 1e-6f ? -expm1f(-x) * rcp_approx(c_squared) : parameter * fmaf(-0.5f, x, 1.0f);
  }
}

/// Adds the velocity that one segment induces at `p` to `sum`. `start` =
/// (a, Gamma/(4 pi)), `vector` = (r0, P); with Masked, the result is zero
/// where |c|^2 <= axis (the axis of a singular segment; axis < 0 when cored).
template <VortexCoreModel Core, bool Masked>
__device__ __forceinline__ void add_interaction(const float3& p, const float4& start,
                                                const float4& vector, float axis, float3& sum) {
  const float r1x = p.x - start.x;
  const float r1y = p.y - start.y;
  const float r1z = p.z - start.z;
  const float r2x = r1x - vector.x;
  const float r2y = r1y - vector.y;
  const float r2z = r1z - vector.z;
  const float r1_squared = fmaf(r1x, r1x, fmaf(r1y, r1y, fmaf(r1z, r1z, kTinySquare)));
  const float r2_squared = fmaf(r2x, r2x, fmaf(r2y, r2y, fmaf(r2z, r2z, kTinySquare)));
  const float inv_r1 = rsqrt_approx(r1_squared);
  const float inv_r2 = rsqrt_approx(r2_squared);
  // r0 x r1: no cancellation for distant targets, unlike r1 x r2.
  const float cx = vector.y * r1z - vector.z * r1y;
  const float cy = vector.z * r1x - vector.x * r1z;
  const float cz = vector.x * r1y - vector.y * r1x;
  const float c_squared = cx * cx + cy * cy + cz * cz;
  const float r1_r2 = (r1_squared * inv_r1) * (r2_squared * inv_r2);
  const float r1_dot_r2 = r1x * r2x + r1y * r2y + r1z * r2z;
  const float d = r1_r2 + fabsf(r1_dot_r2);
  const float e = r1_dot_r2 > 0.0f ? c_squared * rcp_approx(d) : d;
  float scale = start.w * (inv_r1 + inv_r2) * e * core_factor<Core>(c_squared, vector.w);
  if constexpr (Masked) {
    scale = c_squared > axis ? scale : 0.0f;
  }
  sum.x = fmaf(cx, scale, sum.x);
  sum.y = fmaf(cy, scale, sum.y);
  sum.z = fmaf(cz, scale, sum.z);
}

/// The kernels' layout of segment j (see the top of this file and
/// BiotSavartWorkspace); j in [count, padded) and segments that induce
/// nothing (zero length in float, zero circulation) become Gamma = 0 with
/// finite factors. Double arithmetic; r0 is the float difference of the
/// rounded endpoints, so that a target at b gives r2 = 0 exactly.
template <VortexCoreModel Core>
__global__ void prepare_segments_kernel(const VortexSegment* __restrict__ segments, int count,
                                        int padded, Vec3 origin, double radius,
                                        float4* __restrict__ starts, float4* __restrict__ vectors,
                                        float* __restrict__ axes) {
  const int j = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (j >= padded) {
    return;
  }
  if (j >= count) {
    starts[j] = make_float4(0.0f, 0.0f, 0.0f, 0.0f);
    vectors[j] = make_float4(0.0f, 0.0f, 0.0f, 1.0f);
    axes[j] = -1.0f;
    return;
  }
  const VortexSegment s = segments[j];
  const float ax = static_cast<float>(s.start.x - origin.x);
  const float ay = static_cast<float>(s.start.y - origin.y);
  const float az = static_cast<float>(s.start.z - origin.z);
  const float r0x = static_cast<float>(s.end.x - origin.x) - ax;
  const float r0y = static_cast<float>(s.end.y - origin.y) - ay;
  const float r0z = static_cast<float>(s.end.z - origin.z) - az;
  const double r0_squared = static_cast<double>(r0x) * r0x + static_cast<double>(r0y) * r0y +
                            static_cast<double>(r0z) * r0z;
  if (r0_squared == 0.0 || s.circulation == 0.0) {
    starts[j] = make_float4(ax, ay, az, 0.0f);
    vectors[j] = make_float4(r0x, r0y, r0z, 1.0f);
    axes[j] = -1.0f;
    return;
  }
  starts[j] = make_float4(ax, ay, az, static_cast<float>(s.circulation / (4.0 * pi)));
  const double rc_squared = s.core_radius * s.core_radius;
  double parameter = 0.0;
  if constexpr (Core == VortexCoreModel::vatistas) {
    parameter = rc_squared * r0_squared * rc_squared * r0_squared;
  } else if constexpr (Core == VortexCoreModel::rankine) {
    parameter = rc_squared * r0_squared;
  } else {
    parameter = rc_squared > 0.0 ? lamb_oseen_alpha / (rc_squared * r0_squared) : 0.0;
  }
  // A core whose parameter is no normal float (or, for Lamb-Oseen, so large
  // that |c|^2 could be denormal where it matters) is far below the float
  // resolution of positions: the singular law.
  const double largest = Core == VortexCoreModel::lamb_oseen ? 1e30 : FLT_MAX;
  if (rc_squared > 0.0 && parameter >= FLT_MIN && parameter <= largest) {
    vectors[j] = make_float4(r0x, r0y, r0z, static_cast<float>(parameter));
    axes[j] = -1.0f;
    return;
  }
  // Singular: zero on the axis, h <= singular_axis_tolerance |r0| in the
  // reference, widened to the float round-off of h, 2^-24 (R + |r0|) (see
  // core_parameter), as a threshold on |c|^2 = h^2 |r0|^2.
  const double length = sqrt(r0_squared);
  constexpr double float_round_off = 0x1p-24;
  const double axis_h =
      fmax(singular_axis_tolerance * length, 8.0 * float_round_off * (radius + length));
  const double axis = axis_h * axis_h * r0_squared;
  // A tiny P keeps F finite where the mask zeroes it; beyond the axis it is
  // 2^-20 of |c|^4 or less (a relative change of 5e-7 at most, there only).
  double singular_parameter = 0.0;
  if constexpr (Core == VortexCoreModel::vatistas) {
    singular_parameter = fmax(axis * axis * 0x1p-20, static_cast<double>(FLT_MIN));
  } else if constexpr (Core == VortexCoreModel::rankine) {
    singular_parameter = fmax(axis * 0x1p-20, static_cast<double>(FLT_MIN));
  } else {
    singular_parameter = INFINITY;
  }
  vectors[j] = make_float4(r0x, r0y, r0z, static_cast<float>(singular_parameter));
  axes[j] = static_cast<float>(axis);
}

}  // namespace
}  // namespace rotornoise::backends::cuda
