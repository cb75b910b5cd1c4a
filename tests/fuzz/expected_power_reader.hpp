// SPDX-License-Identifier: MIT
// One input of ExpectedPower::load under fuzzing (the seeded mutation loop of
// test_fuzz_readers and the libFuzzer target fuzz_expected_power), read as a 1-, 2- and
// 3-D shard from a seekable stream and from one that cannot seek (a pipe, whose size
// the reader cannot check ahead): each read either refuses it with
// freqmc::invalid_argument, or returns a shard that saves and loads back to the same
// bits, with one count of realizations at every frequency. Anything else escapes as an
// exception other than freqmc::invalid_argument (std::logic_error for a mismatch).
#pragma once

#include <freqmc/analysis/power.hpp>

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>

namespace fuzz {

/// A stream buffer over a string that cannot seek.
class OneWayBuffer : public std::streambuf {
 public:
  explicit OneWayBuffer(const std::string& s) : data_(s) { setg(&data_[0], &data_[0], &data_[0] + data_.size()); }

 private:
  std::string data_;
};

template <int Dim>
bool same_shard(const freqmc::ExpectedPower<Dim>& a, const freqmc::ExpectedPower<Dim>& b) {
  if (a.grid() != b.grid()) return false;
  for (std::size_t f = 0; f < a.grid().size(); ++f) {
    const auto x = a.moments(f).state(), y = b.moments(f).state();
    if (x.n != y.n || x.n != a.realizations() || std::memcmp(&x.mean, &y.mean, sizeof(double)) != 0 ||
        std::memcmp(&x.m2, &y.m2, sizeof(double)) != 0 || std::memcmp(&x.m3, &y.m3, sizeof(double)) != 0 ||
        std::memcmp(&x.m4, &y.m4, sizeof(double)) != 0)
      return false;
  }
  return true;
}

/// Loads `text` as a Dim-D shard from `in`; true when it loaded (and survived its
/// round trip), false when it was refused.
template <int Dim>
bool expected_power_as(std::istream& in) {
  try {
    const freqmc::ExpectedPower<Dim> e = freqmc::ExpectedPower<Dim>::load(in, "fuzzed shard");
    std::stringstream file;
    e.save(file);
    if (!same_shard(freqmc::ExpectedPower<Dim>::load(file, "saved shard"), e))
      throw std::logic_error("an expected power shard does not save and load back to the same bits");
    return true;
  } catch (const freqmc::invalid_argument&) {
    return false;
  }
}

/// The outcome for each of Dim = 1, 2, 3 and both kinds of stream; they must agree.
inline int expected_power(const std::string& text) {
  int loaded = 0;
  auto both = [&](auto dim) {
    constexpr int Dim = decltype(dim)::value;
    std::istringstream seekable(text);
    OneWayBuffer buffer(text);
    std::istream pipe(&buffer);
    const bool a = expected_power_as<Dim>(seekable), b = expected_power_as<Dim>(pipe);
    if (a != b) throw std::logic_error("a shard loads from a seekable stream but not from a pipe, or the reverse");
    loaded += a;
  };
  both(std::integral_constant<int, 1>{});
  both(std::integral_constant<int, 2>{});
  both(std::integral_constant<int, 3>{});
  if (loaded > 1) throw std::logic_error("a shard loads as two different dimensions");
  return loaded;
}

}  // namespace fuzz
