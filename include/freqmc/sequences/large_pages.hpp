// SPDX-License-Identifier: MIT
// freqmc/sequences/large_pages.hpp — an allocator whose large arrays ask the OS for
// huge pages: for the constructions that store at random places in arrays of tens of
// megabytes (PMJ02's rankings and strata), where every store to a 4 KiB page the TLB
// does not hold costs a page walk.
//
// On Linux an array of 2 MiB or more is allocated 2 MiB-aligned, in whole 2 MiB pages,
// and marked MADV_HUGEPAGE: where transparent huge pages are enabled "always" or
// "madvise" (/sys/kernel/mm/transparent_hugepage/enabled), the kernel backs it with
// 2 MiB pages; where they are "never", nothing changes. Smaller arrays, and every
// array elsewhere, come from plain operator new (as std::allocator's do: <memory> is
// not included, which would cost every includer of the samplers 0.05 s of g++). Only
// memory and speed differ, never a value.
#pragma once

#include <cstddef>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace freqmc {
namespace detail {

/// The allocator of the file comment.
/// @tparam T the element type.
template <class T>
struct LargePageAllocator {
  using value_type = T;
  /// Arrays at least this large (bytes) ask for huge pages (on Linux).
  static constexpr std::size_t kHugePage = std::size_t{1} << 21;

  LargePageAllocator() noexcept = default;
  /// @return the largest n allocate() takes: what fits in half the address space.
  static constexpr std::size_t max_size() noexcept { return (std::size_t(-1) / 2) / sizeof(T); }
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    // n ≤ max_size() (std::vector's check before it asks): n·sizeof(T) rounded up to
    // whole 2 MiB pages does not wrap.
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n >= kHugePage / sizeof(T)) {
      const std::size_t bytes = whole_pages(n);
      void* p = ::operator new(bytes, std::align_val_t{kHugePage});
      (void)madvise(p, bytes, MADV_HUGEPAGE);  // a hint: refused, the pages stay small
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n >= kHugePage / sizeof(T)) {
      ::operator delete(p, std::align_val_t{kHugePage});
      return;
    }
#endif
    (void)n;
    ::operator delete(p);
  }

 private:
  static std::size_t whole_pages(std::size_t n) noexcept { return (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage; }
};

template <class T, class U>
bool operator==(const LargePageAllocator<T>&, const LargePageAllocator<U>&) noexcept {
  return true;
}
template <class T, class U>
bool operator!=(const LargePageAllocator<T>&, const LargePageAllocator<U>&) noexcept {
  return false;
}

}  // namespace detail
}  // namespace freqmc
