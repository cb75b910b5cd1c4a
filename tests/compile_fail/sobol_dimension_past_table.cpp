// expect: the Sobol' sequence has 1024 dimensions
// SPDX-License-Identifier: MIT
// Sobol<1025> would read past Joe and Kuo's direction numbers: refused at compile time.
#include <freqmc/patterns/sobol.hpp>

int main() {
  const freqmc::patterns::Sobol<1025> sobol{};
  return static_cast<int>(sobol(16).size());
}
