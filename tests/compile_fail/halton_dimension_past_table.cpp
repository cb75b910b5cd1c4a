// expect: the Halton sequence has 1024 dimensions
// SPDX-License-Identifier: MIT
// Halton<1025> would need a prime base past the table (2 … 8161): refused at compile time.
#include <freqmc/patterns/halton.hpp>

int main() {
  const freqmc::patterns::Halton<1025> halton{};
  return static_cast<int>(halton(16).size());
}
