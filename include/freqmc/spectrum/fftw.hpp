// SPDX-License-Identifier: MIT
// freqmc/spectrum/fftw.hpp — FFTW, once and right. The only header that includes
// fftw3.h (FFTW 3 is GPL-2.0-or-later; everything else in freqmc needs Eigen only).
//
// - Plans are RAII handles (non-copyable), created and destroyed with the planner
//   serialized: FFTW's planner is not thread-safe, only fftw_execute is. Linked with
//   libfftw3_threads (CMake target freqmc::fftw_threads, which defines
//   FREQMC_FFTW_THREADS), freqmc calls fftw_make_planner_thread_safe() once, which
//   protects the one planner of the process. Otherwise planning takes freqmc's lock,
//   a function-local static of an inline function: one per process where the
//   linker merges such statics across shared objects (ELF with default visibility),
//   but one per shared object where it does not (hidden visibility, Windows DLLs).
//   set_planner_lock() likewise sets the lock of the calling object's copy: an
//   application with several objects that plan, or with its own FFTW users, installs
//   the same lock in each.
// - Plans are cached by kind, sizes, rigor and thread count, and executed on new
//   arrays (fftw_execute_dft_r2c and friends), so one plan serves every realization
//   of a sweep and every thread. Plans are made out of place on fftw_malloc'ed
//   scratch arrays: execute() requires fftw_malloc's alignment and distinct arrays.
// - The lock and the cache are never destroyed (a static destroyed at exit could be
//   used by a later destructor, e.g. a plan's in another static).
// - FFTW_ESTIMATE by default; measure or patient planning and wisdom import/export
//   on request. A plan FFTW cannot make is an exception (fft_error), never a crash;
//   so are sizes whose arrays overflow or exceed this machine's memory (FFTW aborts the
//   process when its own allocation fails: freqmc checks before it plans).
#pragma once

#include <fftw3.h>

#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/shared_cache.hpp"
#include "freqmc/core/frequency.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace freqmc {

/// FFTW could not do what was asked: a plan it could not make (no wisdom for a
/// wisdom_only plan), wisdom it could not read or write. A freqmc::invalid_argument, as
/// every error of freqmc's entry points is.
class fft_error : public invalid_argument {
 public:
  using invalid_argument::invalid_argument;
};

/// FFTW's plans as RAII handles, planned under a lock and cached; aligned arrays;
/// wisdom. The only part of freqmc that includes fftw3.h (GPL-2.0-or-later).
namespace fftw {

/// How hard the planner works (FFTW_ESTIMATE, FFTW_MEASURE, FFTW_PATIENT), or plans
/// only from imported wisdom (FFTW_WISDOM_ONLY: no wisdom, no plan, an fft_error).
enum class Rigor { estimate, measure, patient, wisdom_only };

/// The transform. Forward transforms use e^{−2πi k·m/n}, FFTW's sign −1.
enum class Kind { real_to_complex, complex_to_real, complex_forward, complex_backward };

/// A lock for the planner: lock(context) and unlock(context).
struct PlannerLock {
  /// Takes the lock; called with `context`.
  void (*lock)(void*) = nullptr;
  /// Releases it; called with `context`.
  void (*unlock)(void*) = nullptr;
  /// The argument of lock and unlock.
  void* context = nullptr;
};

}  // namespace fftw

namespace detail {

inline std::mutex& default_planner_mutex() {
  static std::mutex* const m = new std::mutex;
  return *m;
}
inline fftw::PlannerLock default_planner_lock() {
  return {[](void* m) { static_cast<std::mutex*>(m)->lock(); },
          [](void* m) { static_cast<std::mutex*>(m)->unlock(); }, &default_planner_mutex()};
}
inline fftw::PlannerLock& planner_lock() {
  static fftw::PlannerLock* const lock = new fftw::PlannerLock(default_planner_lock());
  return *lock;
}

/// Holds the planner for its lifetime; also prepares FFTW's threads once.
class PlannerGuard {
 public:
  PlannerGuard() : lock_(planner_lock()) {
    lock_.lock(lock_.context);
#if defined(FREQMC_FFTW_THREADS)
    static const bool ready = [] {
      fftw_make_planner_thread_safe();
      return fftw_init_threads() != 0;
    }();
    ready_ = ready;
#endif
  }
  ~PlannerGuard() { lock_.unlock(lock_.context); }
  PlannerGuard(const PlannerGuard&) = delete;
  PlannerGuard& operator=(const PlannerGuard&) = delete;
  bool threads_ready() const noexcept { return ready_; }

 private:
  fftw::PlannerLock lock_;
  bool ready_ = false;
};

inline unsigned rigor_flags(fftw::Rigor r) {
  switch (r) {
    case fftw::Rigor::estimate: return FFTW_ESTIMATE;
    case fftw::Rigor::measure: return FFTW_MEASURE;
    case fftw::Rigor::patient: return FFTW_PATIENT;
    case fftw::Rigor::wisdom_only: return FFTW_ESTIMATE | FFTW_WISDOM_ONLY;
  }
  fail("FFTW planning rigor ", static_cast<int>(r), " is not one of estimate, measure, patient, wisdom_only");
}

/// Π dims: refuses sizes that are not positive, and products that overflow.
inline std::size_t transform_size(const std::vector<int>& dims) {
  if (dims.empty()) fail("an FFT needs at least one dimension");
  std::size_t total = 1;
  for (int d : dims) {
    if (d < 1) fail("FFT size ", d, " must be positive");
    if (total > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(d))
      fail("an FFT of ", dims.size(), " dimensions of sizes up to ", d, " overflows the address space");
    total *= static_cast<std::size_t>(d);
  }
  return total;
}

}  // namespace detail

namespace fftw {

/// Replaces the lock that serializes planning (see the header comment). Call it
/// before any planning, from one thread; {nullptr, nullptr} restores freqmc's own.
/// @param lock the lock, or {nullptr, nullptr}.
/// @pre lock.lock and lock.unlock are both null or both set (throws freqmc::invalid_argument).
inline void set_planner_lock(PlannerLock lock) {
  if ((lock.lock == nullptr) != (lock.unlock == nullptr))
    detail::fail("a planner lock needs both lock and unlock, or neither");
  detail::planner_lock() = lock.lock != nullptr ? lock : detail::default_planner_lock();
}

/// An array from fftw_malloc (aligned for FFTW's SIMD), freed by fftw_free.
/// @tparam T the element: double or std::complex<double> (or fftw_complex).
template <class T>
class AlignedArray {
 public:
  /// The empty array (null data).
  AlignedArray() = default;
  /// n elements, uninitialized.
  /// @param n the number of elements.
  /// @pre n elements fit in the address space and in this machine's memory (throws
  ///      freqmc::invalid_argument); std::bad_alloc when fftw_malloc fails.
  explicit AlignedArray(std::size_t n) : size_(n) {
    detail::check_allocation(n, sizeof(T), "an FFT array");
    if (n > 0) {
      data_ = static_cast<T*>(fftw_malloc(sizeof(T) * n));
      if (data_ == nullptr) throw std::bad_alloc();
    }
  }
  /// Takes o's elements; o becomes empty.
  /// @param o another array.
  AlignedArray(AlignedArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  /// Exchanges the elements of this array and o.
  /// @param o another array.
  /// @return this array.
  AlignedArray& operator=(AlignedArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  AlignedArray(const AlignedArray&) = delete;
  AlignedArray& operator=(const AlignedArray&) = delete;
  ~AlignedArray() {
    if (data_ != nullptr) fftw_free(data_);
  }
  /// @{
  /// @return the elements (null when empty).
  T* data() noexcept { return data_; }
  const T* data() const noexcept { return data_; }
  /// @}
  /// @return the number of elements.
  std::size_t size() const noexcept { return size_; }
  /// @{
  /// Unchecked access.
  /// @param i the index.
  /// @pre i < size() (FREQMC_ASSERT).
  /// @return element i.
  T& operator[](std::size_t i) {
    FREQMC_ASSERT(i < size_);
    return data_[i];
  }
  const T& operator[](std::size_t i) const {
    FREQMC_ASSERT(i < size_);
    return data_[i];
  }
  /// @}

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

/// An FFTW plan for a transform of row-major dimensions `dims` (the last one
/// contiguous; for real transforms the complex side has dims.back()/2 + 1 there).
class Plan {
 public:
  /// Plans the transform (under the planner lock) on scratch arrays from fftw_malloc.
  /// @param kind the transform.
  /// @param dims the sizes, row-major.
  /// @param rigor how hard FFTW plans.
  /// @param threads FFTW's threads for this plan.
  /// @pre kind and rigor are enumerators; dims is not empty, every size ≥ 1 and their
  ///      product fits in std::size_t (throws freqmc::invalid_argument).
  /// @pre 1 ≤ threads ≤ kMaxThreads, and threads = 1 unless FFTW's threads are linked
  ///      (FREQMC_FFTW_THREADS) (throws freqmc::invalid_argument).
  /// @pre 4·complex_size() complex values fit in the address space and in this machine's
  ///      memory (throws freqmc::invalid_argument).
  /// @pre FFTW makes the plan; for Rigor::wisdom_only, from imported wisdom (throws
  ///      fft_error).
  Plan(Kind kind, std::vector<int> dims, Rigor rigor = Rigor::estimate, int threads = 1)
      : kind_(kind), dims_(std::move(dims)) {
    if (kind_ != Kind::real_to_complex && kind_ != Kind::complex_to_real && kind_ != Kind::complex_forward &&
        kind_ != Kind::complex_backward)
      detail::fail("FFT kind ", static_cast<int>(kind_), " is not one of real_to_complex, complex_to_real, "
                             "complex_forward, complex_backward");
    real_size_ = detail::transform_size(dims_);
    if (threads < 1 || threads > kMaxThreads)
      detail::fail("FFT thread count ", threads, " must lie in [1, ", kMaxThreads, "]");
    complex_size_ = real_size_ / static_cast<std::size_t>(dims_.back()) *
                    (is_real() ? static_cast<std::size_t>(dims_.back() / 2 + 1) : static_cast<std::size_t>(dims_.back()));
    const unsigned flags = detail::rigor_flags(rigor);
    // The scratch arrays, FFTW's own work space (at most about as much again) and, for
    // complex transforms, both sides: refused up front, since FFTW aborts where its own
    // allocation fails.
    detail::check_allocation(complex_size_, 4 * sizeof(fftw_complex), "an FFT plan's arrays");
    // Plan on scratch arrays from fftw_malloc: the plan then runs on any array with
    // fftw_malloc's alignment (checked in execute).
    AlignedArray<double> in(is_real() ? real_size_ : 2 * complex_size_);
    AlignedArray<fftw_complex> out(complex_size_);
    const int rank = static_cast<int>(dims_.size());
    detail::PlannerGuard guard;
#if defined(FREQMC_FFTW_THREADS)
    if (guard.threads_ready()) fftw_plan_with_nthreads(threads);
#else
    if (threads != 1)
      detail::fail("FFTW was linked without threads (use freqmc::fftw_threads): ", threads, " threads");
#endif
    switch (kind_) {
      case Kind::real_to_complex:
        plan_ = fftw_plan_dft_r2c(rank, dims_.data(), in.data(), out.data(), flags);
        break;
      case Kind::complex_to_real:
        plan_ = fftw_plan_dft_c2r(rank, dims_.data(), out.data(), in.data(), flags);
        break;
      case Kind::complex_forward:
      case Kind::complex_backward:
        plan_ = fftw_plan_dft(rank, dims_.data(), reinterpret_cast<fftw_complex*>(in.data()), out.data(),
                              kind_ == Kind::complex_forward ? FFTW_FORWARD : FFTW_BACKWARD, flags);
        break;
    }
    if (plan_ == nullptr)
      throw fft_error(rigor == Rigor::wisdom_only
                          ? "freqmc: no FFTW wisdom for this transform (Rigor::wisdom_only plans only from imported wisdom)"
                          : "freqmc: FFTW could not make a plan for this transform");
  }
  /// The most threads a plan may ask FFTW for.
  static constexpr int kMaxThreads = 4096;
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;
  ~Plan() {
    detail::PlannerGuard guard;
    fftw_destroy_plan(plan_);
  }

  /// @return the transform.
  Kind kind() const noexcept { return kind_; }
  /// @return the sizes.
  const std::vector<int>& dims() const noexcept { return dims_; }
  /// Elements on the real side (Π dims) and on the complex side.
  /// @return Π dims.
  std::size_t real_size() const noexcept { return real_size_; }
  /// @return Π dims / dims.back() · (dims.back()/2 + 1) for a real transform, Π dims
  ///         for a complex one.
  std::size_t complex_size() const noexcept { return complex_size_; }

  /// Real-to-complex on new arrays (of at least real_size() and complex_size()
  /// elements, aligned as fftw_malloc aligns). Thread-safe.
  /// @param in real_size() doubles.
  /// @param out complex_size() complex values: out[m] = Σ_n in[n] e^{−2πi Σ_j m_j n_j/dims_j}.
  /// @pre the plan is real_to_complex; in and out are non-null, aligned as fftw_malloc
  ///      aligns and distinct (throws freqmc::invalid_argument).
  /// @pre in and out hold real_size() and complex_size() elements (not checked).
  void execute(double* in, std::complex<double>* out) const {
    require(Kind::real_to_complex, in, out);
    fftw_execute_dft_r2c(plan_, in, reinterpret_cast<fftw_complex*>(out));
  }
  /// Complex-to-real (the input is overwritten, as FFTW's c2r does).
  /// @param in complex_size() complex values, overwritten.
  /// @param out real_size() doubles: the unnormalized backward transform (sign +1).
  /// @pre the plan is complex_to_real; in and out are non-null, aligned as fftw_malloc
  ///      aligns and distinct (throws freqmc::invalid_argument).
  /// @pre in and out hold complex_size() and real_size() elements (not checked).
  void execute(std::complex<double>* in, double* out) const {
    require(Kind::complex_to_real, out, in);
    fftw_execute_dft_c2r(plan_, reinterpret_cast<fftw_complex*>(in), out);
  }
  /// Complex-to-complex, forward or backward as planned.
  /// @param in complex_size() complex values.
  /// @param out complex_size() complex values (unnormalized, sign −1 forward, +1 backward).
  /// @pre the plan is complex_forward or complex_backward; in and out are non-null,
  ///      aligned as fftw_malloc aligns and distinct (throws freqmc::invalid_argument).
  /// @pre in and out hold complex_size() elements (not checked).
  void execute(std::complex<double>* in, std::complex<double>* out) const {
    if (kind_ != Kind::complex_forward && kind_ != Kind::complex_backward)
      detail::fail("this FFT plan is not complex-to-complex");
    check_arrays(reinterpret_cast<double*>(in), reinterpret_cast<double*>(out));
    fftw_execute_dft(plan_, reinterpret_cast<fftw_complex*>(in), reinterpret_cast<fftw_complex*>(out));
  }

 private:
  bool is_real() const noexcept { return kind_ == Kind::real_to_complex || kind_ == Kind::complex_to_real; }
  void require(Kind kind, double* real, std::complex<double>* complex) const {
    if (kind_ != kind) detail::fail("this FFT plan is of another kind");
    check_arrays(real, reinterpret_cast<double*>(complex));
  }
  static void check_arrays(double* a, double* b) {
    check_alignment(a);
    check_alignment(b);
    if (a == b) detail::fail("an FFT plan made out of place was given one array for input and output");
  }
  static void check_alignment(double* p) {
    if (p == nullptr) detail::fail("null array given to an FFT");
    if (fftw_alignment_of(p) != 0)
      detail::fail("an FFT array is not aligned as fftw_malloc aligns (use fftw::AlignedArray)");
  }

  Kind kind_;
  std::vector<int> dims_;
  std::size_t real_size_ = 0, complex_size_ = 0;
  fftw_plan plan_ = nullptr;
};

/// A real-to-complex transform of rank 2 or 3 (row-major dims, the last contiguous; the
/// complex side as Plan's) done as batches of smaller transforms: real-to-complex rows
/// (2-D) or planes (3-D), then complex transforms along the first axis. With OpenMP the batches
/// are shared among the threads, and the result does not depend on their number: every
/// batch has a fixed size (kRowBatch or kColumnBatch transforms, the rest of an axis a
/// plan of its own) and
/// each transform is computed by a plan that depends only on its place in the array
/// (one plan per alignment class of the batch's address mod 64 bytes, so that
/// new-array execution keeps the alignment FFTW planned for). The real pass writes the
/// output, the complex pass works in place there.
class BatchedRealTransform {
 public:
  /// @{
  /// Transforms per batch: rows (contiguous) and strided columns, whose batches are
  /// wider so that each strided step reads a run of kColumnBatch·16 bytes.
  static constexpr int kRowBatch = 8, kColumnBatch = 64;
  /// @}
  /// @{
  /// Columns longer than kBufferedLength rows are transformed kBufferedBatch at a time
  /// in a contiguous buffer (their rows copied in, transformed, copied back): each row
  /// of a strided column is another page, and beyond about a thousand of them a
  /// strided batch misses the TLB on every step (2-D, FFTW_ESTIMATE's plans on an AMD
  /// EPYC: a 2048-row column pass 24.8 ms strided, 10.0 ms buffered; at 1024 rows
  /// 2.0 against 1.9, at 640 rows 0.67 against 0.95, where strided stays).
  static constexpr int kBufferedLength = 1024, kBufferedBatch = 8;
  /// @}

  /// Plans the batches (under the planner lock).
  /// With kept = κ > 0 the last pass (along axis 0) runs only on the lines the band
  /// |k_j| ≤ κ needs: last-axis index in [0, κ] and, in 3-D, axis-1 index in [0, κ] ∪
  /// [n_1 − κ, n_1); outside them the output holds the first pass's values, not the
  /// transform. A spectrum read on that band costs less (a fine grid σ times larger than
  /// the band transforms 1/σ of its columns, 1/σ² of its 3-D lines).
  /// @param dims the sizes, row-major, 2 or 3 of them.
  /// @param rigor how hard FFTW plans.
  /// @param kept κ, or 0 for the whole transform.
  /// @pre kept ≥ 0 (throws freqmc::invalid_argument).
  /// @pre 2 ≤ dims.size() ≤ 3, every size ≥ 1 and their product fits in std::size_t; in
  ///      3-D dims[1]·dims[2] ≤ INT_MAX/2 (throws freqmc::invalid_argument).
  /// @pre rigor is an enumerator, and 3·complex_size() complex values fit in the address
  ///      space and in this machine's memory (throws freqmc::invalid_argument).
  /// @pre FFTW makes every batch's plan (throws fft_error).
  explicit BatchedRealTransform(std::vector<int> dims, Rigor rigor = Rigor::estimate, int kept = 0) : dims_(std::move(dims)) {
    if (kept < 0) detail::fail("a batched real FFT keeps a band kept ≥ 0 (0: everything), not ", kept);
    const int rank = static_cast<int>(dims_.size());
    if (rank < 2 || rank > 3) detail::fail("a batched real FFT has rank 2 or 3, not ", rank);
    real_size_ = detail::transform_size(dims_);
    complex_size_ = real_size_ / static_cast<std::size_t>(dims_.back()) * static_cast<std::size_t>(dims_.back() / 2 + 1);
    // FFTW takes the distances between transforms as int: in 3-D a plane of the
    // complex side, dims[1]·(dims[2]/2 + 1) complex values, twice that in doubles.
    if (rank == 3 && static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]) >
                         static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
      detail::fail("a batched real FFT's planes of ", dims_[1], " × ", dims_[2],
                             " values exceed FFTW's int distances");
    const unsigned flags = detail::rigor_flags(rigor);
    detail::check_allocation(complex_size_, 3 * sizeof(fftw_complex), "a batched FFT's arrays");
    AlignedArray<double> in(real_size_ + 64);
    AlignedArray<fftw_complex> a(complex_size_ + 8);
    detail::PlannerGuard guard;
#if defined(FREQMC_FFTW_THREADS)
    if (guard.threads_ready()) fftw_plan_with_nthreads(1);
#endif
    // Pass 0, real-to-complex: rows along the last axis in 2-D, planes of the last two
    // axes in 3-D (a plane at a time: FFTW's 2-D plan is faster than rows and columns
    // done apart). Then complex transforms along axis 0, batches of columns.
    const int L = dims_.back(), H = L / 2 + 1;
    Pass first;
    first.real = true;
    first.real_rank = rank - 1;
    first.lengths[0] = rank == 2 ? L : dims_[1];
    first.lengths[1] = L;
    first.in_dist = rank == 2 ? L : static_cast<std::ptrdiff_t>(dims_[1]) * L;
    first.out_dist = rank == 2 ? H : static_cast<std::ptrdiff_t>(dims_[1]) * H;
    first.ranges.push_back({0, dims_[0]});  // every row (2-D) or plane (3-D)
    if (rank == 3) first.batch = 1;
    passes_.push_back(first);
    Pass columns;
    columns.length = dims_[0];
    columns.stride = first.out_dist;  // the complex extents after axis 0
    columns.batch = kColumnBatch;
    if (dims_[0] > kBufferedLength) {
      columns.buffered = true;
      columns.batch = kBufferedBatch;
    }
    // The lines along axis 0: every one, or those of the band (runs of κ + 1 along the
    // last axis, one run per kept axis-1 index in 3-D).
    const std::ptrdiff_t run = kept > 0 && kept + 1 < H ? kept + 1 : H;
    if (rank == 2) {
      columns.ranges.push_back({0, run});
    } else {
      const int n1 = dims_[1];
      for (int k1 = 0; k1 < n1; ++k1)
        if (kept == 0 || 2 * kept + 1 >= n1 || k1 <= kept || k1 >= n1 - kept)
          columns.ranges.push_back({static_cast<std::ptrdiff_t>(k1) * H, run});
    }
    passes_.push_back(columns);
    try {
      AlignedArray<fftw_complex> buffer(columns.buffered ? static_cast<std::size_t>(dims_[0]) * kBufferedBatch : 0);
      for (Pass& p : passes_)
        plan_pass(p, flags, in.data(), reinterpret_cast<double*>(p.buffered ? buffer.data() : a.data()));
    } catch (...) {
      destroy_plans();  // the lock is held: no destructor runs for a half-made object
      throw;
    }
  }
  BatchedRealTransform(const BatchedRealTransform&) = delete;
  BatchedRealTransform& operator=(const BatchedRealTransform&) = delete;
  ~BatchedRealTransform() {
    detail::PlannerGuard guard;
    destroy_plans();
  }

  /// @return Π dims.
  std::size_t real_size() const noexcept { return real_size_; }
  /// @return Π dims / dims.back() · (dims.back()/2 + 1).
  std::size_t complex_size() const noexcept { return complex_size_; }

  /// in (real_size() doubles, left unchanged) → out (complex_size()), both aligned as
  /// fftw_malloc aligns, and distinct. Thread-safe.
  /// @param in real_size() doubles.
  /// @param out complex_size() complex values, as Plan's real_to_complex gives them.
  /// @pre in and out are non-null, aligned as fftw_malloc aligns and distinct (throws
  ///      freqmc::invalid_argument).
  /// @pre in and out hold real_size() and complex_size() elements (not checked).
  void execute(double* in, std::complex<double>* out) const {
    for (double* p : {in, reinterpret_cast<double*>(out)})
      if (p == nullptr || fftw_alignment_of(p) != 0)
        detail::fail("a batched FFT's arrays must be non-null and aligned as fftw_malloc aligns");
    if (reinterpret_cast<double*>(out) == in) detail::fail("a batched FFT needs distinct input and output arrays");
    run_pass(passes_[0], in, reinterpret_cast<double*>(out));
    for (std::size_t q = 1; q < passes_.size(); ++q)
      run_pass(passes_[q], reinterpret_cast<double*>(out), reinterpret_cast<double*>(out));
  }

 private:
  struct Variant {
    bool rest;        // the batch of the leftover transforms of a group
    int alignment;    // (in offset mod 64, out offset mod 64) packed
    fftw_plan plan;
  };
  struct Pass {
    bool real = false;
    int real_rank = 1, lengths[2] = {0, 0};  // the real pass: rank-1 rows or rank-2 planes
    int length = 0;                          // a complex pass: the transform's length
    bool buffered = false;                   // a complex pass: through a buffer of `batch` interleaved lines
    std::ptrdiff_t stride = 1, in_dist = 1, out_dist = 1;
    std::ptrdiff_t batch = kRowBatch;
    /// (first transform, count) runs of the transforms to make, all of one count.
    std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>> ranges;
    std::vector<Variant> plans;
  };
  // Offsets in doubles of the batch starting at transform t0, on each side.
  static std::ptrdiff_t in_offset(const Pass& p, std::ptrdiff_t t0) noexcept {
    return (p.real ? 1 : 2) * t0 * p.in_dist;
  }
  static std::ptrdiff_t out_offset(const Pass& p, std::ptrdiff_t t0) noexcept { return 2 * t0 * p.out_dist; }
  static int alignment_class(std::ptrdiff_t in_doubles, std::ptrdiff_t out_doubles) noexcept {
    return static_cast<int>(((in_doubles * 8) % 64) * 64 + (out_doubles * 8) % 64);
  }
  void destroy_plans() noexcept {
    for (Pass& p : passes_)
      for (Variant& v : p.plans) fftw_destroy_plan(v.plan);
    passes_.clear();
  }
  const Variant* find(const Pass& p, bool rest, int alignment) const noexcept {
    for (const Variant& v : p.plans)
      if (v.rest == rest && v.alignment == alignment) return &v;
    return nullptr;
  }
  void plan_pass(Pass& p, unsigned flags, double* real, double* a) {
    for (const auto& [start, count] : p.ranges) {
    const std::ptrdiff_t batches = count / p.batch, rest = count % p.batch;
    for (std::ptrdiff_t q = 0; q <= batches; ++q) {
      const bool is_rest = q == batches;
      const int howmany = static_cast<int>(is_rest ? rest : p.batch);
      if (howmany == 0) continue;
      const std::ptrdiff_t t0 = start + q * p.batch, io = in_offset(p, t0), oo = out_offset(p, t0);
      const int cls = p.buffered ? 0 : alignment_class(io, oo);
      if (find(p, is_rest, cls) != nullptr) continue;
      int n[1] = {p.length};
      fftw_plan plan = nullptr;
      if (p.buffered)  // in place in the buffer `a`: element r of line j at r·batch + j
        plan = fftw_plan_many_dft(1, n, howmany, reinterpret_cast<fftw_complex*>(a), nullptr, static_cast<int>(p.batch), 1,
                                  reinterpret_cast<fftw_complex*>(a), nullptr, static_cast<int>(p.batch), 1,
                                  FFTW_FORWARD, flags);
      else if (p.real)
        plan = fftw_plan_many_dft_r2c(p.real_rank, p.real_rank == 1 ? p.lengths + 1 : p.lengths, howmany, real + io,
                                      nullptr, 1, static_cast<int>(p.in_dist), reinterpret_cast<fftw_complex*>(a + oo),
                                      nullptr, 1, static_cast<int>(p.out_dist), flags);
      else
        plan = fftw_plan_many_dft(1, n, howmany, reinterpret_cast<fftw_complex*>(a + io), nullptr,
                                  static_cast<int>(p.stride), static_cast<int>(p.in_dist),
                                  reinterpret_cast<fftw_complex*>(a + oo), nullptr, static_cast<int>(p.stride),
                                  static_cast<int>(p.out_dist), FFTW_FORWARD, flags);
      if (plan == nullptr)
        throw fft_error(flags & FFTW_WISDOM_ONLY
                            ? "freqmc: no FFTW wisdom for a batched transform (Rigor::wisdom_only plans only from imported wisdom)"
                            : "freqmc: FFTW could not make a plan for a batched transform");
      p.plans.push_back({is_rest, cls, plan});
    }
    }
  }
  void run_pass(const Pass& p, double* source, double* target) const {
    // Every batch of every run, as one flat loop (so that threads share all of them).
    const auto& runs = p.ranges;
    const std::ptrdiff_t per_run = (runs.front().second + p.batch - 1) / p.batch;  // runs have one length
    const std::ptrdiff_t batches = per_run * static_cast<std::ptrdiff_t>(runs.size());
    // A buffered pass: one buffer per thread, each a multiple of 64 bytes (so all are
    // aligned as the plan's was).
    const auto lines = static_cast<std::size_t>(p.length) * static_cast<std::size_t>(p.batch);
    int threads = 1;
#if defined(_OPENMP)
    if (p.buffered) threads = omp_get_max_threads();
#endif
    AlignedArray<std::complex<double>> buffers(p.buffered ? lines * static_cast<std::size_t>(threads) : 0);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t q = 0; q < batches; ++q) {
      const auto& [start, count] = runs[static_cast<std::size_t>(q / per_run)];
      const std::ptrdiff_t t0 = start + q % per_run * p.batch;
      const bool is_rest = t0 + p.batch > start + count;
      const std::ptrdiff_t io = in_offset(p, t0), oo = out_offset(p, t0);
      const Variant* v = find(p, is_rest, p.buffered ? 0 : alignment_class(io, oo));
      if (p.buffered) {
        int me = 0;
#if defined(_OPENMP)
        me = omp_get_thread_num();
#endif
        std::complex<double>* const buffer = buffers.data() + static_cast<std::size_t>(me) * lines;
        auto* const from = reinterpret_cast<std::complex<double>*>(source + io);
        auto* const to = reinterpret_cast<std::complex<double>*>(target + oo);
        // In, transformed, out. Whole batches copy a constant size (inlined moves, not a
        // call per line).
        const auto through_buffer = [&](auto bytes) {
          for (std::ptrdiff_t r = 0; r < p.length; ++r) std::memcpy(buffer + r * p.batch, from + r * p.stride, bytes);
          fftw_execute_dft(v->plan, reinterpret_cast<fftw_complex*>(buffer), reinterpret_cast<fftw_complex*>(buffer));
          for (std::ptrdiff_t r = 0; r < p.length; ++r) std::memcpy(to + r * p.stride, buffer + r * p.batch, bytes);
        };
        if (is_rest)
          through_buffer(static_cast<std::size_t>(start + count - t0) * sizeof(std::complex<double>));
        else
          through_buffer(std::integral_constant<std::size_t, kBufferedBatch * sizeof(std::complex<double>)>{});
      } else if (p.real)
        fftw_execute_dft_r2c(v->plan, source + io, reinterpret_cast<fftw_complex*>(target + oo));
      else
        fftw_execute_dft(v->plan, reinterpret_cast<fftw_complex*>(source + io), reinterpret_cast<fftw_complex*>(target + oo));
    }
  }

  std::vector<int> dims_;
  std::size_t real_size_ = 0, complex_size_ = 0;
  std::vector<Pass> passes_;
};

}  // namespace fftw

namespace detail {

/// FFTW's plans by (kind, sizes, rigor, threads) (core/shared_cache.hpp).
struct FftwPlanTag {};
using PlanCache = SharedCache<FftwPlanTag, std::tuple<fftw::Kind, std::vector<int>, fftw::Rigor, int>, fftw::Plan>;

}  // namespace detail

namespace fftw {

/// The cached plan for (kind, dims, rigor, threads), made on first use. Plans are
/// immutable and shared: execute them from any thread.
/// @param kind the transform.
/// @param dims the sizes, row-major.
/// @param rigor how hard FFTW plans.
/// @param threads FFTW's threads for the plan.
/// @pre as Plan's constructor (throws freqmc::invalid_argument, fft_error).
/// @return the shared plan.
inline std::shared_ptr<const Plan> plan(Kind kind, const std::vector<int>& dims, Rigor rigor = Rigor::estimate,
                                        int threads = 1) {
  return detail::PlanCache::instance().get(std::make_tuple(kind, dims, rigor, threads), [&] {
    return std::make_shared<const Plan>(kind, dims, rigor, threads);
  });
}

/// Drops every cached plan (plans still held elsewhere live on).
inline void clear_plan_cache() { detail::PlanCache::instance().clear(); }

/// Adds FFTW wisdom from a file (as written by export_wisdom). FFTW's reader checks the
/// syntax; a file it refuses adds nothing.
/// @param path the file.
/// @pre FFTW reads wisdom from the file (throws fft_error).
inline void import_wisdom(const std::string& path) {
  detail::PlannerGuard guard;
  if (fftw_import_wisdom_from_filename(path.c_str()) == 0)
    throw fft_error("freqmc: could not read FFTW wisdom from '" + path + "' (missing, unreadable, or not FFTW wisdom)");
}

/// Writes FFTW's accumulated wisdom (plans measured so far) to a file.
/// @param path the file.
/// @pre FFTW writes the file (throws fft_error).
inline void export_wisdom(const std::string& path) {
  detail::PlannerGuard guard;
  if (fftw_export_wisdom_to_filename(path.c_str()) == 0)
    throw fft_error("freqmc: could not write FFTW wisdom to '" + path + "'");
}

}  // namespace fftw
}  // namespace freqmc
