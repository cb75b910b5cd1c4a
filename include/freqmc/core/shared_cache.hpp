// SPDX-License-Identifier: MIT
// freqmc/core/shared_cache.hpp — the one idiom of the library's plan caches (FFTW's
// plans in spectrum/fftw.hpp, the non-uniform FFT's in spectrum/fast/plan_cache.hpp):
// immutable values shared by key between calls and threads.
//   - A value is made outside the lock (planning can take seconds, and other keys'
//     lookups should not wait for it); when two threads make the same key at once,
//     the first to insert wins and the other's copy is dropped: every caller gets the
//     same object.
//   - Values are shared_ptr<const Value>: clear() drops the cache's references, and a
//     value still in use lives on until its last holder lets it go.
//   - The cache itself is never destroyed (a static destroyed at exit could outlive
//     the state its values need, FFTW's, or be used by another static's destructor).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace freqmc {
namespace detail {

/// Values of type Value shared by Key (ordered by <); Tag tells caches of the same
/// types apart.
template <class Tag, class Key, class Value>
class SharedCache {
 public:
  /// The process's cache of this Tag, built on first use, never destroyed.
  static SharedCache& instance() {
    static SharedCache* const cache = new SharedCache;
    return *cache;
  }

  /// The value of `key`, made by make() (returning shared_ptr<const Value>) on first use.
  template <class Make>
  std::shared_ptr<const Value> get(const Key& key, Make&& make) {
    {
      std::lock_guard<std::mutex> hold(mutex_);
      const auto it = values_.find(key);
      if (it != values_.end()) return it->second;
    }
    std::shared_ptr<const Value> made = std::forward<Make>(make)();  // outside the lock
    std::lock_guard<std::mutex> hold(mutex_);
    return values_.emplace(key, std::move(made)).first->second;  // a concurrent twin wins the race
  }

  /// The number of values held.
  std::size_t size() {
    std::lock_guard<std::mutex> hold(mutex_);
    return values_.size();
  }

  /// Drops the cache's references (values still held elsewhere live on).
  void clear() {
    std::lock_guard<std::mutex> hold(mutex_);
    values_.clear();
  }

 private:
  SharedCache() = default;
  std::mutex mutex_;
  std::map<Key, std::shared_ptr<const Value>> values_;
};

}  // namespace detail
}  // namespace freqmc
