// SPDX-License-Identifier: MIT
// freqmc/analysis/sweep.hpp — variance sweeps: run_sweep runs samplers × integrands ×
// N × realizations and keeps, for every cell (sampler, integrand, N), the error
// I_N − I of each realization r (a SweepResult, sweep_result.hpp).
//
// Integrands of a sweep may be random families: realization r of a cell then
// integrates member r of the family (error averaged over patterns and integrands,
// E_f E_S (I_N − I)²).
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/analysis/sweep_result.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"

namespace freqmc {

/// A sampler of a sweep: a name and a generator (N, realization) → pattern.
/// @tparam Dim the dimension.
template <int Dim>
struct SweepSampler {
  /// The sampler's name (run_sweep checks it: non-empty, valid UTF-8, no quote, backslash
  /// or control character, unique among the samplers).
  std::string name;
  /// draw(N, r): the N-point pattern of realization r.
  std::function<SamplingPattern<Dim>(std::size_t, std::uint64_t)> draw;
};

/// An integrand of a sweep: a name and the error of a pattern for realization r
/// (a fixed integrand ignores r; a random family integrates its member r).
/// @tparam Dim the dimension.
template <int Dim>
struct SweepIntegrand {
  /// The integrand's name (run_sweep checks it: non-empty, valid UTF-8, no quote,
  /// backslash or control character, unique among the integrands).
  std::string name;
  /// error(pattern, r): the error I_N − I of the pattern in realization r.
  std::function<double(const SamplingPattern<Dim>&, std::uint64_t)> error;
};

/// A sampler from a pattern generator, copied into `draw`: draw(N, r) = generator(N, r).
/// @tparam Generator a pattern generator G(N, realization) with a `dimension`.
/// @param name the sampler's name.
/// @param generator the generator.
/// @return the sampler {name, draw}.
template <class Generator>
SweepSampler<Generator::dimension> sweep_sampler(std::string name, Generator generator) {
  return {std::move(name), [generator](std::size_t N, std::uint64_t r) { return generator(N, r); }};
}
/// A fixed integrand, which must know its integral.
/// @tparam F an integrand with integral() (static_asserts say so).
/// @param name the integrand's name.
/// @param f the integrand, copied.
/// @return the integrand {name, error}, error(p, r) = integration_error(p, f) for every r.
template <class F>
SweepIntegrand<F::dimension> sweep_integrand(std::string name, F f) {
  detail::require_integral<F>();
  return {std::move(name), [f](const SamplingPattern<F::dimension>& p, std::uint64_t) { return integration_error(p, f); }};
}
/// A random family: `family(r)` is the member integrated in realization r.
/// @tparam Family a callable, family(r) an integrand with integral() (static_asserts say so
///         of the integrand).
/// @param name the family's name.
/// @param family the family, copied.
/// @return the integrand {name, error}, error(p, r) = integration_error(p, family(r)).
template <class Family>
auto sweep_family(std::string name, Family family) {
  using F = std::decay_t<decltype(family(std::uint64_t{}))>;
  detail::require_integral<F>();
  return SweepIntegrand<F::dimension>{std::move(name), [family](const SamplingPattern<F::dimension>& p, std::uint64_t r) {
                                        return integration_error(p, family(r));
                                      }};
}

/// Runs every sampler × integrand × N over realizations [first, first + count).
/// Each realization draws one pattern per (sampler, N) and evaluates every integrand
/// on it. `progress` (e.g. stderr) gets a line per (sampler, N). Refuses, before any
/// work: empty lists, names that are empty, repeated or not JSON-safe, samplers or
/// integrands without a function, N = 0 or repeated, no realizations, a range past
/// 2^64 − 1, and results that would not fit in memory. An error that is not finite is
/// refused, naming the sampler, integrand, N and realization; so is any refusal from
/// the sampler or the integrand (the context is put in front of its message).
/// @tparam Dim the dimension.
/// @param samplers the samplers.
/// @param integrands the integrands (fixed ones and random families).
/// @param Ns the numbers of points N.
/// @param first the first realization.
/// @param count the number of realizations.
/// @param progress where the progress lines go, or null for none.
/// @pre samplers, integrands and Ns not empty (throws freqmc::invalid_argument).
/// @pre count ≥ 1 and first + count ≤ 2^64 − 1 (throws freqmc::invalid_argument).
/// @pre every name non-empty, valid UTF-8 without a quote, backslash or control
///      character, and unique among the samplers and among the integrands; every draw and
///      every error function not empty (throws freqmc::invalid_argument).
/// @pre every N ≥ 1, within size_t and unique (throws freqmc::invalid_argument).
/// @pre a realization index and an error for each of count × samplers × integrands × Ns
///      fit in the address space and in this machine's memory (throws
///      freqmc::invalid_argument).
/// @pre every draw(N, r) and error(pattern, r) succeeds, and every error is finite
///      (throws freqmc::invalid_argument, naming the sampler, integrand, N and realization).
/// @return a cell per (sampler, integrand, N) with the errors of realizations first …
///         first + count − 1, sorted by (sampler, integrand, N); a cell's seconds are the
///         generation of its patterns and its own integrand's evaluations.
template <int Dim>
SweepResult run_sweep(const std::vector<SweepSampler<Dim>>& samplers, const std::vector<SweepIntegrand<Dim>>& integrands,
                      const std::vector<std::uint64_t>& Ns, std::uint64_t first, std::uint64_t count,
                      std::FILE* progress = nullptr) {
  if (samplers.empty()) detail::fail("run_sweep: no samplers");
  if (integrands.empty()) detail::fail("run_sweep: no integrands");
  if (Ns.empty()) detail::fail("run_sweep: no N");
  detail::check_realizations(first, count, "run_sweep");
  for (std::size_t i = 0; i < samplers.size(); ++i) {
    detail::check_sweep_name(samplers[i].name);
    if (!samplers[i].draw) detail::fail("run_sweep: sampler \"", samplers[i].name, "\" has no generator (empty draw)");
    for (std::size_t j = 0; j < i; ++j)
      if (samplers[j].name == samplers[i].name) detail::fail("run_sweep: two samplers are named \"", samplers[i].name, "\"");
  }
  for (std::size_t i = 0; i < integrands.size(); ++i) {
    detail::check_sweep_name(integrands[i].name);
    if (!integrands[i].error)
      detail::fail("run_sweep: integrand \"", integrands[i].name, "\" has no error function (empty error)");
    for (std::size_t j = 0; j < i; ++j)
      if (integrands[j].name == integrands[i].name)
        detail::fail("run_sweep: two integrands are named \"", integrands[i].name, "\"");
  }
  for (std::size_t i = 0; i < Ns.size(); ++i) {
    if (Ns[i] == 0) detail::fail("run_sweep: N[", i, "] = 0 (a pattern needs at least one point)");
    if constexpr (sizeof(std::size_t) < sizeof(std::uint64_t))
      if (Ns[i] > std::numeric_limits<std::size_t>::max()) detail::fail("run_sweep: N[", i, "] = ", Ns[i], " exceeds size_t");
    for (std::size_t j = 0; j < i; ++j)
      if (Ns[j] == Ns[i]) detail::fail("run_sweep: N = ", Ns[i], " appears twice (N[", j, "] and N[", i, "])");
  }
  // Every cell keeps a realization index and an error per realization.
  const std::size_t per_realization = sizeof(std::uint64_t) + sizeof(double);
  const std::size_t cells = samplers.size() * integrands.size() * Ns.size();
  if (count > std::numeric_limits<std::size_t>::max() / cells)
    detail::fail("run_sweep: ", count, " realizations × ", cells, " cells overflow the address space");
  detail::check_allocation(static_cast<std::size_t>(count) * cells, per_realization, "run_sweep: the table of errors");
  SweepResult result;
  for (const auto& s : samplers)
    for (const std::uint64_t N : Ns) {
      const std::size_t base = result.cells.size();
      for (const auto& f : integrands) {
        SweepCell c;
        c.sampler = s.name;
        c.integrand = f.name;
        c.N = N;
        c.realizations.reserve(static_cast<std::size_t>(count));
        c.errors.reserve(static_cast<std::size_t>(count));
        result.cells.push_back(std::move(c));
      }
      using clock = std::chrono::steady_clock;
      double generation = 0;
      std::vector<double> evaluation(integrands.size(), 0.0);
      for (std::uint64_t r = first; r - first < count; ++r) {
        const auto t0 = clock::now();
        std::optional<SamplingPattern<Dim>> pattern;
        try {
          pattern.emplace(s.draw(static_cast<std::size_t>(N), r));
        } catch (const invalid_argument& e) {
          detail::rethrow_with(e, "run_sweep: sampler \"", s.name, "\" at N = ", N, ", realization ", r);
        }
        auto t = clock::now();
        generation += std::chrono::duration<double>(t - t0).count();
        for (std::size_t j = 0; j < integrands.size(); ++j) {
          SweepCell& cell = result.cells[base + j];
          double error = 0;
          try {
            error = integrands[j].error(*pattern, r);
          } catch (const invalid_argument& e) {
            detail::rethrow_with(e, "run_sweep: ", cell.describe(), ", realization ", r);
          }
          if (!std::isfinite(error))
            detail::fail("run_sweep: ", cell.describe(), ", realization ", r, ": the error is ", error);
          cell.realizations.push_back(r);
          cell.errors.push_back(error);
          const auto t1 = clock::now();
          evaluation[j] += std::chrono::duration<double>(t1 - t).count();
          t = t1;
        }
      }
      // A cell's time is that of its estimates: the patterns' generation and its own
      // integrand's evaluations.
      double seconds = generation;
      for (std::size_t j = 0; j < integrands.size(); ++j) {
        result.cells[base + j].seconds = generation + evaluation[j];
        seconds += evaluation[j];
      }
      if (progress)
        std::fprintf(progress, "sweep: %s N = %llu, realizations %llu…%llu: %.2f s\n", s.name.c_str(),
                     static_cast<unsigned long long>(N), static_cast<unsigned long long>(first),
                     static_cast<unsigned long long>(first + count - 1), seconds);
    }
  result.sort();
  return result;
}

}  // namespace freqmc
