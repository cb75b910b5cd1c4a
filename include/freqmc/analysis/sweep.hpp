// SPDX-License-Identifier: MIT
// freqmc/analysis/sweep.hpp — variance sweeps: run_sweep runs samplers × integrands ×
// N × realizations and keeps, for every cell (sampler, integrand, N), the error
// I_N − I of each realization r (a SweepResult, sweep_result.hpp).
//
// Integrands of a sweep may be random families: realization r of a cell then
// integrates member r of the family (error averaged over patterns and integrands,
// E_f E_S (I_N − I)²).
//
// Progressive generators (a pattern's first M points do not depend on N: Sobol',
// Halton, Poisson) give every N of a realization from one pass: their points are made
// in chunks of 4096 into one buffer, each integrand sums f over the chunk, and the error
// at N is the prefix sum S_N/N − I. That is O(N_max) per realization instead of O(ΣN), and
// no pattern of N_max points is stored.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/analysis/sweep_result.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/summation.hpp"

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
  /// For a progressive generator, fill(first, count, r, out, stride): points first …
  /// first + count − 1 of draw(N, r) for any N > first + count − 1, uniform weights,
  /// axis j of point first + i at out[j·stride + i]. Empty otherwise. With it (and every
  /// integrand's `sum`), run_sweep streams all N of a realization from one pass.
  std::function<void(std::uint64_t, std::size_t, std::uint64_t, double*, std::size_t)> fill = {};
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
  /// Optional, for the progressive path: sum(points, stride, count, r) = Σ_i f(x_i) over
  /// `count` points (axis j of point i at points[j·stride + i]) of the integrand of
  /// realization r, and integral(r) = its I. Both empty, or both set.
  std::function<double(const double*, std::size_t, std::size_t, std::uint64_t)> sum = {};
  /// I of the integrand of realization r (with `sum`).
  std::function<double(std::uint64_t)> integral = {};
};

namespace detail {

template <class F, class = void>
struct has_values : std::false_type {};
template <class F>
struct has_values<F, std::void_t<decltype(std::declval<const F&>().values(static_cast<const double*>(nullptr), std::size_t{},
                                                                          std::size_t{}, static_cast<double*>(nullptr)))>>
    : std::true_type {};

template <class G, class = void>
struct has_fill : std::false_type {};
template <class G>
struct has_fill<G, std::void_t<decltype(std::declval<const G&>().fill(std::uint64_t{}, std::size_t{}, std::uint64_t{},
                                                                         static_cast<double*>(nullptr), std::size_t{}))>>
    : std::true_type {};

/// A generator read progressively through a stream per realization (patterns::Pmj02):
/// generator.stream(r) with fill(first, count, out, stride), realization() and
/// restart(r).
template <class G, class = void>
struct has_stream : std::false_type {};
template <class G>
struct has_stream<G, std::void_t<decltype(std::declval<const G&>().stream(std::uint64_t{}).fill(
                                     std::uint64_t{}, std::size_t{}, static_cast<double*>(nullptr), std::size_t{})),
                                 decltype(std::declval<const G&>().stream(std::uint64_t{}).restart(std::uint64_t{})),
                                 decltype(std::declval<const G&>().stream(std::uint64_t{}).realization())>>
    : std::true_type {};

/// The stream of the realization a sweep is reading, kept between its chunks (a
/// sampler's copies share it; the mutex keeps concurrent readers correct).
template <class Stream>
struct SharedStream {
  std::mutex mutex;
  std::optional<Stream> stream;
};

/// Σ_i f(x_i) over `count` points stored by axis (axis j of point i at x[j·stride + i]):
/// blocks of 256 values (from f.values(points, stride, count, out) where the integrand
/// has that batch form, else f(x) point by point), each summed in eight lanes of
/// compensated sums (Knuth's branch-free TwoSum, lanes independent so that they run as
/// SIMD lanes), all merged with compensation. Error ≤ 2u·Σ|f(x_i)| + O(count·u²) (each
/// lane's compensated sum, and the merge). A value that is not finite is refused,
/// naming the point.
template <class F>
double sum_over_points(const F& f, const double* x, std::size_t stride, std::size_t count) {
  constexpr int Dim = F::dimension;
  constexpr std::size_t L = 8, kBlock = 256;
  auto point = [&](std::size_t i) {
    Point<Dim> p;
    for (int j = 0; j < Dim; ++j) p[j] = x[static_cast<std::size_t>(j) * stride + i];
    return p;
  };
  alignas(64) double v[kBlock];
  double s[L] = {}, c[L] = {};
  CompensatedSum total;
  for (std::size_t b = 0; b < count; b += kBlock) {
    const std::size_t m = std::min(kBlock, count - b);
    if constexpr (has_values<F>::value)
      f.values(x + b, stride, m, v);
    else
      for (std::size_t i = 0; i < m; ++i) v[i] = static_cast<double>(f(point(b + i)));
    std::size_t i = 0;
    for (; i + L <= m; i += L)
      for (std::size_t l = 0; l < L; ++l) {
        const double t = s[l] + v[i + l], z = t - s[l];  // TwoSum: s + v = t + e exactly
        c[l] += (s[l] - (t - z)) + (v[i + l] - z);
        s[l] = t;
      }
    for (; i < m; ++i) total.add(v[i]);
  }
  for (std::size_t l = 0; l < L; ++l) {
    total.add(s[l]);
    total.add(c[l]);
  }
  const double value = total.value();
  if (!std::isfinite(value))
    for (std::size_t k = 0; k < count; ++k) {
      const double e = static_cast<double>(f(point(k)));
      if (!std::isfinite(e)) fail("the integrand is ", e, " at ", text<Dim>(point(k)), ": an estimate needs finite values");
    }
  if (!std::isfinite(value)) fail("the sum Σ_i f(x_i) over ", count, " points overflows");
  return value;
}

}  // namespace detail

/// A sampler from a pattern generator, copied into `draw`: draw(N, r) = generator(N, r);
/// and into `fill` when the generator is progressive: it has fill(first, count, r, out,
/// stride), as patterns::Sobol, patterns::Halton and patterns::Poisson; or stream(r),
/// whose fill(first, count, out, stride) builds the realization as far as it is read
/// (patterns::Pmj02): `fill` then keeps the stream of the last realization read (its
/// points, 24 bytes each up to a power of two ≥ the last point read), and starts over,
/// in the same memory, when another is asked for.
/// @tparam Generator a pattern generator G(N, realization) with a `dimension`.
/// @param name the sampler's name.
/// @param generator the generator.
/// @return the sampler {name, draw}.
template <class Generator>
SweepSampler<Generator::dimension> sweep_sampler(std::string name, Generator generator) {
  SweepSampler<Generator::dimension> s{std::move(name), [generator](std::size_t N, std::uint64_t r) { return generator(N, r); }};
  if constexpr (detail::has_fill<Generator>::value)
    s.fill = [generator](std::uint64_t first, std::size_t count, std::uint64_t r, double* out, std::size_t stride) {
      generator.fill(first, count, r, out, stride);
    };
  else if constexpr (detail::has_stream<Generator>::value) {
    using Stream = decltype(generator.stream(std::uint64_t{}));
    auto shared = std::make_shared<detail::SharedStream<Stream>>();
    s.fill = [generator, shared](std::uint64_t first, std::size_t count, std::uint64_t r, double* out, std::size_t stride) {
      const std::lock_guard<std::mutex> lock(shared->mutex);
      if (!shared->stream)
        shared->stream.emplace(generator.stream(r));
      else if (shared->stream->realization() != r)
        shared->stream->restart(r);
      shared->stream->fill(first, count, out, stride);
    };
  }
  return s;
}
/// A fixed integrand, which must know its integral.
/// @tparam F an integrand with integral() (static_asserts say so).
/// @param name the integrand's name.
/// @param f the integrand, copied.
/// @return the integrand {name, error}, error(p, r) = integration_error(p, f) for every r.
template <class F>
SweepIntegrand<F::dimension> sweep_integrand(std::string name, F f) {
  detail::require_integral<F>();
  return {std::move(name), [f](const SamplingPattern<F::dimension>& p, std::uint64_t) { return integration_error(p, f); },
          [f](const double* x, std::size_t stride, std::size_t count, std::uint64_t) {
            return detail::sum_over_points(f, x, stride, count);
          },
          [f](std::uint64_t) { return static_cast<double>(f.integral()); }};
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
  return SweepIntegrand<F::dimension>{
      std::move(name), [family](const SamplingPattern<F::dimension>& p, std::uint64_t r) { return integration_error(p, family(r)); },
      [family](const double* x, std::size_t stride, std::size_t count, std::uint64_t r) {
        return detail::sum_over_points(family(r), x, stride, count);
      },
      [family](std::uint64_t r) { return static_cast<double>(family(r).integral()); }};
}

namespace detail {

/// Appends the empty cells (sampler, f, N) of every integrand f, room for `count` errors.
template <int Dim>
void add_sweep_cells(SweepResult& result, const std::string& sampler, const std::vector<SweepIntegrand<Dim>>& integrands,
                     std::uint64_t N, std::uint64_t count) {
  for (const auto& f : integrands) {
    SweepCell c;
    c.sampler = sampler;
    c.integrand = f.name;
    c.N = N;
    c.realizations.reserve(static_cast<std::size_t>(count));
    c.errors.reserve(static_cast<std::size_t>(count));
    result.cells.push_back(std::move(c));
  }
}

/// run_sweep's progressive path for one sampler (see the file comment): per realization
/// one pass over points 0 … N_max − 1 in chunks that end at every N, the error at N
/// S_N/N − I from the compensated prefix sums S_N. A cell's seconds are those of its
/// estimates made alone: the pass up to its N (generation, and its integrand's sums).
template <int Dim>
void stream_sweep(const SweepSampler<Dim>& s, const std::vector<SweepIntegrand<Dim>>& integrands,
                  const std::vector<std::uint64_t>& Ns, std::uint64_t first, std::uint64_t count, SweepResult& result,
                  std::FILE* progress) {
  constexpr std::size_t kStreamChunk = 4096;
  const std::size_t J = integrands.size(), base = result.cells.size();
  std::vector<std::size_t> order(Ns.size());
  for (std::size_t n = 0; n < Ns.size(); ++n) order[n] = n;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return Ns[a] < Ns[b]; });
  for (const std::uint64_t N : Ns) add_sweep_cells(result, s.name, integrands, N, count);
  using clock = std::chrono::steady_clock;
  std::vector<double> buffer(std::size_t{Dim} * kStreamChunk), evaluation(J), integral(J);
  std::vector<CompensatedSum> sums(J);
  double total = 0;
  for (std::uint64_t r = first; r - first < count; ++r) {
    double generation = 0;
    std::fill(evaluation.begin(), evaluation.end(), 0.0);
    std::fill(sums.begin(), sums.end(), CompensatedSum());
    for (std::size_t j = 0; j < J; ++j) {
      try {
        integral[j] = integrands[j].integral(r);
      } catch (const invalid_argument& e) {
        rethrow_with(e, "run_sweep: integrand \"", integrands[j].name, "\", realization ", r);
      }
      if (!std::isfinite(integral[j]))
        fail("run_sweep: integrand \"", integrands[j].name, "\", realization ", r, ": its integral is ", integral[j]);
    }
    std::uint64_t done = 0;
    for (const std::size_t n : order) {
      const std::uint64_t N = Ns[n];
      while (done < N) {
        const auto m = static_cast<std::size_t>(std::min<std::uint64_t>(kStreamChunk, N - done));
        auto t = clock::now();
        try {
          s.fill(done, m, r, buffer.data(), kStreamChunk);
        } catch (const invalid_argument& e) {
          rethrow_with(e, "run_sweep: sampler \"", s.name, "\" at N = ", N, ", realization ", r);
        }
        auto t1 = clock::now();
        generation += std::chrono::duration<double>(t1 - t).count();
        for (std::size_t j = 0; j < J; ++j) {
          t = t1;
          try {
            sums[j].add(integrands[j].sum(buffer.data(), kStreamChunk, m, r));
          } catch (const invalid_argument& e) {
            rethrow_with(e, "run_sweep: ", result.cells[base + n * J + j].describe(), ", realization ", r,
                         ", points ", done, " … ", done + m - 1);
          }
          t1 = clock::now();
          evaluation[j] += std::chrono::duration<double>(t1 - t).count();
        }
        done += m;
      }
      for (std::size_t j = 0; j < J; ++j) {
        SweepCell& cell = result.cells[base + n * J + j];
        const double error = sums[j].value() / static_cast<double>(N) - integral[j];
        if (!std::isfinite(error)) fail("run_sweep: ", cell.describe(), ", realization ", r, ": the error is ", error);
        cell.realizations.push_back(r);
        cell.errors.push_back(error);
        cell.seconds += generation + evaluation[j];
      }
    }
    for (std::size_t j = 0; j < J; ++j) total += evaluation[j];
    total += generation;
  }
  if (progress)
    std::fprintf(progress, "sweep: %s, %zu N up to %llu in one pass, realizations %llu…%llu: %.2f s\n", s.name.c_str(),
                 Ns.size(), static_cast<unsigned long long>(Ns[order.back()]), static_cast<unsigned long long>(first),
                 static_cast<unsigned long long>(first + count - 1), total);
}

}  // namespace detail

/// Runs every sampler × integrand × N over realizations [first, first + count).
/// Each realization draws one pattern per (sampler, N) and evaluates every integrand
/// on it; or, for a sampler with `fill` when every integrand has `sum` (what
/// sweep_sampler, sweep_integrand and sweep_family give for progressive generators),
/// makes one pass per realization over N_max points and takes every N's error from the
/// prefix sums (the same errors to rounding: both are compensated sums). `progress` (e.g. stderr) gets a line per (sampler, N). Refuses, before any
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
  bool every_sum = true;
  for (const auto& f : integrands) {
    if (static_cast<bool>(f.sum) != static_cast<bool>(f.integral))
      detail::fail("run_sweep: integrand \"", f.name, "\" has ", f.sum ? "a sum but no integral" : "an integral but no sum");
    every_sum = every_sum && f.sum;
  }
  SweepResult result;
  for (const auto& s : samplers) {
    if (s.fill && every_sum) {
      detail::stream_sweep(s, integrands, Ns, first, count, result, progress);
      continue;
    }
    for (const std::uint64_t N : Ns) {
      const std::size_t base = result.cells.size();
      detail::add_sweep_cells(result, s.name, integrands, N, count);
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
  }
  result.sort();
  return result;
}

}  // namespace freqmc
