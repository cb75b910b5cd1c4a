// expect: a Density needs double pdf\(double x\) const and double quantile\(double u\) const
// SPDX-License-Identifier: MIT
// Importance sampling inverts the density's CDF: a density without quantile() is refused.
#include <freqmc/patterns/importance.hpp>

struct OnlyPdf {
  double pdf(double) const { return 1.0; }
};

int main() {
  const freqmc::patterns::Importance<OnlyPdf> importance{OnlyPdf{}};
  return static_cast<int>(importance(16).size());
}
