// expect: CranleyPatterson's generator must return a SamplingPattern of its own dimension
// SPDX-License-Identifier: MIT
// A generator that says it is 3-D but returns 2-D patterns cannot be shifted in 3-D.
#include <freqmc/patterns/poisson.hpp>
#include <freqmc/patterns/randomize.hpp>

struct Mislabelled {
  static constexpr int dimension = 3;
  freqmc::SamplingPattern<2> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return freqmc::patterns::Poisson<2>{}(N, realization);
  }
};

int main() {
  const freqmc::patterns::CranleyPatterson<Mislabelled> shifted{};
  return static_cast<int>(shifted(16).size());
}
