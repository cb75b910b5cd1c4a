// expect: the lattice sequence's generating vector has 3600 dimensions
// SPDX-License-Identifier: MIT
// LatticeSequence<3601> would read past the Cools–Kuo–Nuyens vector: refused at compile time.
#include <freqmc/patterns/lattice.hpp>

int main() {
  const freqmc::patterns::LatticeSequence<3601> lattice{};
  return static_cast<int>(lattice(16).size());
}
