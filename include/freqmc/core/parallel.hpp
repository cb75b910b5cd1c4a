// SPDX-License-Identifier: MIT
// freqmc/core/parallel.hpp — what the library's OpenMP loops share.
#pragma once

#include <exception>

namespace freqmc {
namespace detail {

/// The first exception thrown in the iterations of a parallel loop, kept for after the
/// loop: an exception must not leave an OpenMP region (the program would terminate).
/// Each iteration catches everything and calls capture(); after the loop, rethrow().
/// Without OpenMP the same code keeps the first exception of a serial loop.
class FirstException {
 public:
  /// In a catch block: keeps the exception being handled, unless one is kept already.
  void capture() noexcept {
#if defined(_OPENMP)
#pragma omp critical(freqmc_first_exception)
#endif
    if (!error_) error_ = std::current_exception();
  }
  /// Rethrows the kept exception, if there is one.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::exception_ptr error_;
};

}  // namespace detail
}  // namespace freqmc
