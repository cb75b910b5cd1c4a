// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/quad.hpp — four doubles in one vector: the unit of the spreading's
// Horner chains and row updates (spectrum/fast/spread.hpp).
//
// Eigen chooses its packets by the build's flags (__AVX__, __SSE2__…), when the header
// is read, so a loop written with Eigen arrays is SSE2 in a generic x86-64 build even
// inside a function compiled for AVX2. The compilers' vector types (GCC's and Clang's
// vector_size) are lowered by the target of the function they are in: one AVX register
// in a function built for AVX2, two SSE2 registers in a generic one. So the spreading is
// written with Quad, once, and compiled for both (sequences/cpu_dispatch.hpp).
//
// Quads are passed by reference, never by value: a 32-byte vector argument of a function
// built without AVX has another ABI than with it (GCC's -Wpsabi note).
#pragma once

#include <cstring>

#include "freqmc/sequences/config.hpp"

namespace freqmc {
namespace detail {

#if defined(__GNUC__) || defined(__clang__)
/// Four doubles, operated on element-wise (a * b + c is four lanes; a scalar operand is
/// broadcast).
typedef double Quad __attribute__((vector_size(4 * sizeof(double))));
#else
/// Four doubles, operated on element-wise (compilers without vector types: plain loops).
struct Quad {
  double v[4];
  double& operator[](int i) noexcept { return v[i]; }
  double operator[](int i) const noexcept { return v[i]; }
  friend Quad operator*(const Quad& a, double s) noexcept { return {{a.v[0] * s, a.v[1] * s, a.v[2] * s, a.v[3] * s}}; }
  friend Quad operator*(double s, const Quad& a) noexcept { return a * s; }
  friend Quad operator+(const Quad& a, const Quad& b) noexcept {
    return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}};
  }
};
#endif

/// Unrolls the loop that follows completely (a loop of constant count over registers).
#if defined(__clang__)
#define FREQMC_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define FREQMC_UNROLL _Pragma("GCC unroll 16")
#else
#define FREQMC_UNROLL
#endif

/// q = the four doubles at p (any alignment).
FREQMC_ALWAYS_INLINE void load_quad(Quad& q, const double* p) noexcept { std::memcpy(&q, p, sizeof(Quad)); }
/// The four doubles at p (any alignment) = q.
FREQMC_ALWAYS_INLINE void store_quad(double* p, const Quad& q) noexcept { std::memcpy(p, &q, sizeof(Quad)); }

}  // namespace detail
}  // namespace freqmc
