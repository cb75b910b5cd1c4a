// expect: this type is not an integrand
// SPDX-License-Identifier: MIT
// A lambda has no dimension: estimate() must say how to make it an integrand.
#include <freqmc/freqmc.hpp>

int main() {
  const auto pattern = freqmc::patterns::regular_grid<1>(4);
  const auto f = [](const freqmc::Point<1>& x) { return x[0]; };
  return static_cast<int>(freqmc::estimate(pattern, f));
}
