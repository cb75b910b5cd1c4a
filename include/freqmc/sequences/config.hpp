// SPDX-License-Identifier: MIT
// freqmc/sequences/config.hpp — what every header of the library may need first: the
// annotation of functions that device code may call, and the precondition macro.
//
// The sequence layer (sequences/) is what a renderer's hot loop, or a GPU kernel,
// calls: no Eigen, no exceptions, no allocation in a query, noexcept throughout, usable
// under -fno-exceptions. Its functions carry FREQMC_HOST_DEVICE, empty by default; a
// CUDA or HIP build defines it (to __host__ __device__) before including any header.
/// @file
/// The configuration macros: FREQMC_HOST_DEVICE, FREQMC_ASSERT, FREQMC_NOEXCEPT,
/// FREQMC_ALWAYS_INLINE.
#pragma once

#include <cassert>

#ifndef FREQMC_HOST_DEVICE
/// The annotation of the functions device code may call: empty by default; a CUDA or
/// HIP build defines it (to __host__ __device__) before including any header.
#define FREQMC_HOST_DEVICE
#endif

/// Precondition checks on hot paths (unchecked indexing, sample indices, stream
/// indices). Define FREQMC_ASSERT before including any freqmc header to route them
/// elsewhere: to a handler that logs, to nothing, or (tests) to one that throws (see
/// FREQMC_NOEXCEPT). The default is assert(): checked in
/// debug builds, free under NDEBUG.
#ifndef FREQMC_ASSERT
#define FREQMC_ASSERT(condition) assert(condition)
#endif

/// The exception specification of every function that checks a precondition with
/// FREQMC_ASSERT (the samplers' value(), the per-index kernels): noexcept, unless a
/// build that routes FREQMC_ASSERT to a throwing handler also defines FREQMC_NOEXCEPT
/// (to nothing), so that the exception reaches the caller.
#ifndef FREQMC_NOEXCEPT
#define FREQMC_NOEXCEPT noexcept
#endif

/// A function inlined wherever it is called: the per-value kernels of the samplers,
/// whose loops vectorize only once the kernel is inlined (compilers' size limits
/// would keep some of them calls: Clang's for a generic x86-64 build, for instance),
/// and the loop of a block draw, so that it is compiled for the target of the function
/// that calls it (sequences/cpu_dispatch.hpp).
#if defined(__GNUC__) || defined(__clang__)
#define FREQMC_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FREQMC_ALWAYS_INLINE inline
#endif
