// SPDX-License-Identifier: MIT
// Same bits on any machine and compiler: known-answer digests of every sampler and
// every stochastic generator at fixed seeds.
//
// Each digest is the 64-bit FNV-1a hash (G. Fowler, L. C. Noll, K.-P. Vo; offset basis
// 14695981039346656037, prime 1099511628211) of the IEEE-754 bits of 2^16 values, in
// a fixed order, little-endian. The table was recorded once and is checked in: a change
// of any value's last bit on any compiler, target or thread count fails the case that
// holds it. A change made on purpose updates the table in the same commit and says why
// (FREQMC_PRINT_DIGESTS=1 prints the table the build computes).
#include <catch2/catch.hpp>

#include <freqmc/freqmc.hpp>
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pixel.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

using namespace freqmc;
using namespace freqmc::samplers;

namespace {

class Fnv1a {
 public:
  void add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int byte = 0; byte < 8; ++byte) {
      h_ ^= (bits >> (8 * byte)) & 0xFFu;
      h_ *= 1099511628211ull;
    }
    ++count_;
  }
  std::uint64_t value() const { return h_; }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
  std::uint64_t count_ = 0;
};

// The recorded digests (see the file comment).
const std::map<std::string, std::uint64_t>& recorded() {
  static const std::map<std::string, std::uint64_t> table = {
#include "digests.inc"
  };
  return table;
}

void check_digest(const std::string& name, const Fnv1a& digest) {
  INFO(name << ": " << digest.count() << " values");
  REQUIRE(digest.count() == 65536);
  if (std::getenv("FREQMC_PRINT_DIGESTS") != nullptr) {
    std::printf("    {\"%s\", 0x%016llXull},\n", name.c_str(), static_cast<unsigned long long>(digest.value()));
    return;
  }
  const auto it = recorded().find(name);
  REQUIRE(it != recorded().end());
  CHECK(digest.value() == it->second);
}

// 2^16 values of a sampler: 4 pixels (two near the origin, two with keys that use
// every bit) × `samples` indices × the rest of the dimensions, pixel slowest.
template <class Sampler>
void check_sampler(const std::string& name, const Sampler& sampler, std::uint32_t samples) {
  const Pixel pixels[] = {Pixel::at(0, 0), Pixel::at(3, 7), Pixel::at(0xFFFFFFFFu, 12345),
                          Pixel::from_key(0x9E3779B97F4A7C15ull)};
  const std::uint32_t dimensions = 65536 / 4 / samples;
  Fnv1a digest;
  for (const Pixel p : pixels)
    for (std::uint32_t i = 0; i < samples; ++i)
      for (std::uint32_t d = 0; d < dimensions; ++d) digest.add(sampler.value(p, i, d));
  check_digest(name, digest);
}

template <class Sampler>
void check_decorrelations(const std::string& name, std::uint32_t samples, std::uint64_t seed = 12345) {
  check_sampler(name + " shared", Sampler(seed, Decorrelation::shared), samples);
  check_sampler(name + " scramble", Sampler(seed, Decorrelation::scramble), samples);
  check_sampler(name + " shift", Sampler(seed, Decorrelation::shift), samples);
}

// 2^16 values of a generator: realizations 0 … R − 1 of N points each (coordinates
// point by point; the last realization cut at 2^16 values).
template <class Generator>
void check_generator(const std::string& name, const Generator& generator, std::size_t N) {
  constexpr int Dim = Generator::dimension;
  Fnv1a digest;
  for (std::uint64_t r = 0; digest.count() < 65536; ++r) {
    const auto pattern = generator(N, r);
    REQUIRE(pattern.size() == N);
    for (std::size_t i = 0; i < N; ++i)
      for (int j = 0; j < Dim && digest.count() < 65536; ++j) digest.add(pattern.point(i)(j));
  }
  check_digest(name, digest);
}

}  // namespace

TEST_CASE("every sampler gives the recorded bits at fixed seeds", "[digests]") {
  check_decorrelations<SobolSampler>("SobolSampler", 1024);
  check_decorrelations<BasicSobolSampler<patterns::SobolRandomization::owen>>("Sobol owen", 256);
  check_decorrelations<BasicSobolSampler<patterns::SobolRandomization::digital_shift>>("Sobol digital_shift", 1024);
  check_sampler("Sobol none shared", BasicSobolSampler<patterns::SobolRandomization::none>(0, Decorrelation::shared),
                1024);
  check_decorrelations<Pmj02Sampler>("Pmj02Sampler", 1024);
  check_decorrelations<PoissonSampler>("PoissonSampler", 1024);
  for (const auto d : {Decorrelation::shared, Decorrelation::scramble, Decorrelation::shift}) {
    const std::string suffix = d == Decorrelation::shared ? " shared" : d == Decorrelation::scramble ? " scramble" : " shift";
    check_sampler("JitteredSampler 32" + suffix, JitteredSampler(32, 12345, d), 1024);
    check_sampler("HaltonSampler owen" + suffix, HaltonSampler(12345, d), 1024);
    check_sampler("HaltonSampler permutation" + suffix,
                  HaltonSampler(12345, d, HaltonSampler::Randomization::permutation), 1024);
    check_sampler("LatticeSampler" + suffix, LatticeSampler(12345, d), 1024);
  }
  check_sampler("HaltonSampler none shared", HaltonSampler(0, Decorrelation::shared, HaltonSampler::Randomization::none),
                1024);
  check_sampler("ZOrder SobolSampler 16", ZOrder<SobolSampler>(SobolSampler(12345), 16, 7), 16);
  check_sampler("ZOrder Pmj02Sampler 16", ZOrder<Pmj02Sampler>(Pmj02Sampler(12345), 16, 7), 16);
}

TEST_CASE("every stochastic generator gives the recorded bits at fixed seeds", "[digests]") {
  using namespace patterns;
  check_generator("Poisson<2>", Poisson<2>{12345}, 4096);
  check_generator("Jittered<2>", Jittered<2>{12345}, 4096);
  check_generator("Jittered<3>", Jittered<3>{12345}, 4096);
  check_generator("LatinHypercube<2>", LatinHypercube<2>{12345}, 4096);
  check_generator("MultiJittered", MultiJittered{12345}, 4096);
  check_generator("CorrelatedMultiJittered", CorrelatedMultiJittered{12345}, 4096);
  check_generator("PMJ", Pmj<2>{12345}, 4096);
  check_generator("PMJ02", Pmj02<2>{12345}, 4096);
  check_generator("Sobol<2> owen_fast", Sobol<2>{12345}, 4096);
  check_generator("Sobol<4> owen", Sobol<4>{12345, SobolRandomization::owen}, 2048);
  check_generator("Sobol<2> digital_shift", Sobol<2>{12345, SobolRandomization::digital_shift}, 4096);
  check_generator("Sobol<3> none", Sobol<3>{0, SobolRandomization::none, 5}, 4096);
  check_generator("Halton<2> owen", Halton<2>{12345}, 4096);
  check_generator("Halton<3> permutation", Halton<3>{12345, HaltonRandomization::permutation, 2}, 4096);
  check_generator("LatticeSequence<2> shifted", LatticeSequence<2>{12345, true}, 4096);
  check_generator("Korobov<2> shifted", Korobov<2>{12345, true}, 4093);  // 8 realizations and part of a 9th
  check_generator("PoissonDisk<2>", PoissonDisk<2>{12345}, 1024);
  check_generator("BestCandidate<2>", BestCandidate<2>{12345}, 1024);
}
