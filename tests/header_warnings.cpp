// SPDX-License-Identifier: MIT
// The public templates instantiated, for tests/header_warnings.sh: a header's templates
// give no warning until their bodies are instantiated, and a renderer or an analysis
// instantiates them with its own flags (-Wconversion, -Wsign-conversion, …). Compiled
// with -fsyntax-only; nothing here runs.
#include <freqmc/fft.hpp>
#include <freqmc/io/point_pattern.hpp>
#include <freqmc/patterns/best_candidate.hpp>
#include <freqmc/patterns/poisson_disk.hpp>
#include <freqmc/transforms/decay.hpp>
#include <freqmc/transforms/periodizing.hpp>
#if __has_include(<nlohmann/json.hpp>)
#include <freqmc/analysis/convergence_json.hpp>
#endif

#include <complex>
#include <cstdint>
#include <sstream>
#include <vector>

namespace freqmc {
template class FrequencyGrid<1>;
template class FrequencyGrid<2>;
template class FrequencyGrid<3>;
template class FrequencyList<1>;
template class FrequencyList<2>;
template class FrequencyList<3>;
template class Spectrum<1>;
template class Spectrum<2>;
template class Spectrum<3>;
template class SamplingPattern<1>;
template class SamplingPattern<2>;
template class SamplingPattern<3>;
template class SamplingPatternView<1>;
template class SamplingPatternView<2>;
template class SamplingPatternView<3>;
template SamplingPattern<1> point_set_pattern<1>(const PointSets&, std::size_t);
template SamplingPattern<2> point_set_pattern<2>(const PointSets&, std::size_t);
template SamplingPattern<3> point_set_pattern<3>(const PointSets&, std::size_t);
template class PowerSpectrum<1>;
template class PowerSpectrum<2>;
template class PowerSpectrum<3>;
template class ExpectedPower<1>;
template class ExpectedPower<2>;
template class ExpectedPower<3>;
template class FastSpectrum<1>;
template class FastSpectrum<2>;
template class FastSpectrum<3>;
template struct PoissonMoments<2>;
template struct JitteredMoments<1>;
template struct JitteredMoments<2>;
template struct JitteredMoments<3>;
template struct LatinHypercubeMoments<1>;
template struct LatinHypercubeMoments<2>;
template struct LatinHypercubeMoments<3>;
template struct FixedPatternMoments<2>;
template struct ShiftedMoments<JitteredMoments<2>>;

namespace integrands {
template class Gaussian<1>;
template class Gaussian<2>;
template class Gaussian<3>;
template class TrigonometricPolynomial<1>;
template class TrigonometricPolynomial<2>;
template class TrigonometricPolynomial<3>;
template class NonPeriodicFactor<Polynomial>;
template class NonPeriodicFactor<Exponential>;
template class NonPeriodicFactor<ProductPeakFactor>;
template class NonPeriodicFactor<GaussianFactor>;
template class NonPeriodicFactor<ContinuousFactor>;
template class NonPeriodicFactor<DiscontinuousFactor>;
template class NonPeriodicFactor<OscillatoryFactor>;
template class FactorProduct<ProductPeakFactor, 1>;
template class FactorProduct<ProductPeakFactor, 2>;
template class FactorProduct<ProductPeakFactor, 3>;
template class FactorProduct<GaussianFactor, 2>;
template class FactorProduct<ContinuousFactor, 2>;
template class FactorProduct<DiscontinuousFactor, 3>;
template class FactorProduct<Polynomial, 2>;
template class GenzOscillatory<1>;
template class GenzOscillatory<2>;
template class GenzOscillatory<3>;
template class GenzCornerPeak<1>;
template class GenzCornerPeak<2>;
template class GenzCornerPeak<3>;
template struct RandomGenz<GenzFamily::oscillatory, 2>;
template struct RandomGenz<GenzFamily::product_peak, 3>;
template struct RandomGenz<GenzFamily::corner_peak, 3>;
template struct RandomGenz<GenzFamily::gaussian, 1>;
template struct RandomGenz<GenzFamily::continuous, 2>;
template struct RandomGenz<GenzFamily::discontinuous, 3>;
template GenzProductPeak<3> genz_product_peak<3>(const Point<3>&, const Point<3>&);
template GenzGaussian<3> genz_gaussian<3>(const Point<3>&, const Point<3>&);
template GenzContinuous<3> genz_continuous<3>(const Point<3>&, const Point<3>&);
template GenzDiscontinuous<2> genz_discontinuous<2>(const Point<2>&, const Point<2>&);
}  // namespace integrands

namespace patterns {
template struct Poisson<1>;
template struct Poisson<2>;
template struct Poisson<3>;
template struct Jittered<1>;
template struct Jittered<2>;
template struct Jittered<3>;
template struct LatinHypercube<2>;
template struct LatinHypercube<3>;
template struct Regular<1>;
template struct Regular<2>;
template struct Regular<3>;
template struct Sobol<1>;
template struct Sobol<2>;
template struct Sobol<4>;
template struct Halton<1>;
template struct Halton<2>;
template struct Halton<3>;
template struct Korobov<2>;
template struct Korobov<3>;
template struct RankOneLattice<2>;
template struct RankOneLattice<3>;
template struct LatticeSequence<1>;
template struct LatticeSequence<2>;
template struct LatticeSequence<3>;
template struct PoissonDisk<2>;
template struct PoissonDisk<3>;
template struct BestCandidate<2>;
template struct CranleyPatterson<Regular<2>>;
template struct CranleyPatterson<Jittered<3>>;
template struct Importance<LinearDensity>;
template struct Importance<PiecewiseConstantDensity, Jittered<1>>;
template struct Importance<ArcsineDensity, Jittered<1>>;
}  // namespace patterns

namespace samplers {
template class BasicSobolSampler<patterns::SobolRandomization::owen_fast>;
template class BasicSobolSampler<patterns::SobolRandomization::owen>;
template class BasicSobolSampler<patterns::SobolRandomization::digital_shift>;
template class BasicSobolSampler<patterns::SobolRandomization::none>;
template class ZOrder<SobolSampler>;
template class ZOrder<Pmj02Sampler>;
}  // namespace samplers
}  // namespace freqmc

namespace {

using namespace freqmc;

double f1(const Point<1>& x) { return x[0]; }

/// Every analysis and spectrum entry point of dimension Dim, on one generator and one
/// integrand of that dimension.
template <int Dim, class Generator, class F>
void analyses(const Generator& generator, const F& f) {
  const FrequencyGrid<Dim> grid(4);
  const SamplingPattern<Dim> p = generator(16, 0);
  (void)estimate(p, f);
  (void)integration_error(p, f);
  (void)integrand_spectrum(f, grid);
  (void)aliasing_error(p, f, grid);
  (void)aliasing_error(p, direct_spectrum(p, grid), f);
  (void)error_contributions(p, f, grid);
  (void)direct_spectrum(p, grid);
  (void)direct_spectrum(p, FrequencyList<Dim>(std::vector<Frequency<Dim>>{Frequency<Dim>{}}));
  (void)direct_spectrum(p, Frequency<Dim>{});
  (void)direct_spectrum(p.view(), grid);
  (void)squared_discrepancy_bounded(p, DiscrepancyKind::centered);
  (void)discrepancy(p.view(), DiscrepancyKind::l2star);
  (void)wraparound_discrepancy_from_spectrum(p, 2);
  (void)net_check(p, 0, 4, 2);
  (void)net_check(p.view(), 0, 4, 2);
  (void)spectrum(p, grid);
  (void)spectrum(p, grid, 1e-9);
  (void)fast_spectrum(p, grid, 1e-9);
  (void)FastSpectrum<Dim>(grid, 1e-9, p.size())(p);
  const PowerSpectrum<Dim> power = periodogram(p, grid);
  (void)periodogram(p, grid, 1e-9);
  std::ostringstream out;
  write_csv(out, power);
  write_csv(out, radial_average(power));
  const ExpectedPower<Dim> expected = expected_power(generator, 16, grid, 0, 2);
  (void)expected_power(generator, 16, grid, 0, 2, 1e-9);
  (void)spectral_mse(expected, 16, integrand_power(f, grid));
  (void)family_power([&f](std::uint64_t) { return f; }, grid, 0, 2);
  (void)predicted_variance(JitteredMoments<Dim>{2}, f, grid);
  (void)predicted_variance(LatinHypercubeMoments<Dim>{16}, f, grid);
  (void)predicted_variance(ShiftedMoments<JitteredMoments<Dim>>{JitteredMoments<Dim>{2}}, f, grid);
  (void)predicted_variance(FixedPatternMoments<Dim>(p, grid), f, grid);
  (void)measured_error(generator, 16, f, 0, 2);
  const std::vector<SweepSampler<Dim>> samplers = {sweep_sampler("generator", generator)};
  const std::vector<SweepIntegrand<Dim>> integrands = {sweep_integrand("f", f),
                                                       sweep_family("family", [&f](std::uint64_t) { return f; })};
  (void)run_sweep(samplers, integrands, {16}, 0, 2);
  (void)patterns::cranley_patterson(p, Point<Dim>(Point<Dim>::Constant(0.5)));
  (void)patterns::product(p, patterns::regular_grid<1>(4));
}

template <class Sampler>
void sampler(const Sampler& s) {
  (void)samplers::pixel_pattern<2>(s, samplers::Pixel::at(1, 2), 16);
  (void)samplers::pixel_pattern<3>(s, samplers::Pixel::at(1, 2), 16, samplers::consecutive_dimensions<3>(4));
  (void)expected_power(samplers::pixel_patterns<2>(s), 16, FrequencyGrid<2>(4), 0, 2);
  (void)s.pair(samplers::Pixel::at(1, 2), 3, 1);
  (void)s.pair_float(samplers::Pixel::at(1, 2), 3, 1);
  (void)s.value_float(samplers::Pixel::at(1, 2), 3, 1);
  (void)s.value_bits(samplers::Pixel::at(1, 2), 3, 1);
  double block[3 * 11];
  float block_float[3 * 11];
  const auto b = samplers::SampleBlock::of_samples(2, 3).with_dimensions(1, 11);
  s.fill(samplers::Pixel::at(1, 2), b, block, b.size());
  s.fill(samplers::Pixel::at(1, 2), b, block_float, b.size());
}

[[maybe_unused]] void instantiate() {
  using namespace freqmc::integrands;
  const auto gaussian1 = Gaussian<1>::isotropic(Point<1>(0.5), 0.1);
  const auto gaussian2 = Gaussian<2>::isotropic(Point<2>(0.5, 0.5), 0.1);
  const auto gaussian3 = Gaussian<3>::isotropic(Point<3>(0.5, 0.5, 0.5), 0.1);
  analyses<1>(patterns::Jittered<1>{1}, gaussian1);
  analyses<2>(patterns::Jittered<2>{1}, gaussian2);
  analyses<3>(patterns::Jittered<3>{1}, gaussian3);
  analyses<1>(patterns::Simpson{}, separable(gaussian1));
  analyses<2>(patterns::Poisson<2>{1}, separable(gaussian1, Box(0.25, 0.75)));
  analyses<3>(patterns::Halton<3>{1}, separable(gaussian1, gaussian1, Box(0.25, 0.75)));
  analyses<2>(patterns::Sobol<2>{1}, power_law<2>(2.5, 4, 1));
  analyses<3>(patterns::LatinHypercube<3>{1}, power_law<3>(3.5, 2, 1));
  analyses<1>(patterns::GaussLegendre{}, sampled<1>(f1, 4));
  analyses<2>(patterns::Pmj02<2>{1}, sampled<2>([](const Point<2>& x) { return x[0] * x[1]; }, 4));
  analyses<2>(patterns::MultiJittered{1}, Disk(Point<2>(0.5, 0.5), 0.25));
  analyses<2>(patterns::CorrelatedMultiJittered{1}, RandomHalfPlane{1}(0));
  analyses<2>(patterns::Pmj<2>{1}, RandomBilinearRamp{1}(0));
  analyses<2>(patterns::FibonacciLattice{}, RandomGaussian{1}(0));
  analyses<2>(patterns::PoissonDisk<2>{1}, RandomDisk{1}(0));
  analyses<2>(patterns::Jittered<2>{1}, QuarterDisk());
  analyses<2>(patterns::Sobol<2>{1}, QuarterDiskRamp());
  analyses<2>(patterns::Halton<2>{1}, Triangle());
  analyses<2>(patterns::Poisson<2>{1}, LowerTriangle());
  const patterns::Importance<patterns::LinearDensity> importance{patterns::LinearDensity(0.5)};
  (void)estimate(importance(16, 0), callable<1>(f1));
  (void)measured_error(importance, 16, callable<1>(f1, 0.5), 0, 2);

  {  // the boundary's share of a non-periodic integrand's aliasing, 1-D to 3-D
    const integrands::FactorProduct<integrands::Exponential, 1> e1({integrands::Exponential(1.0)});
    const auto p1 = patterns::Poisson<1>{1}(8, 0);
    (void)boundary_aliasing_error(p1, direct_spectrum(p1, FrequencyGrid<1>(4)), e1, 3).value;
    const auto g2 = integrands::genz_gaussian<2>(Point<2>(1.0, 2.0), Point<2>(0.5, 0.5));
    const auto p2 = patterns::Poisson<2>{1}(8, 0);
    (void)boundary_aliasing_error(p2, direct_spectrum(p2, FrequencyGrid<2>(4)), g2).truncation_bound;
    const auto g3 = integrands::genz_continuous<3>(Point<3>(1.0, 2.0, 3.0), Point<3>(0.5, 0.5, 0.5));
    const auto p3 = patterns::Poisson<3>{1}(8, 0);
    (void)boundary_aliasing_error(p3.view(), direct_spectrum(p3, FrequencyGrid<3>(2)), g3, 2).boundary;
  }
  {
    using namespace freqmc::transforms;
    const auto product = callable<2>([](const Point<2>& x) { return x[0] * x[1]; }, 0.25);
    const auto baker = transformed(product, Baker{});
    const auto polynomial = transformed(callable<1>(f1, 0.5), transforms::Polynomial(2));
    const auto sidi = transformed(callable<3>([](const Point<3>& x) { return x[2]; }, 0.5), Sidi(3));
    const auto tanh_sinh = transformed(product, TanhSinh());
    (void)baker.integral();
    (void)polynomial(Point<1>(0.5));
    (void)sidi.integral();
    (void)tanh_sinh.predicted_exponent();
    (void)transformed(product, Identity{})(Point<2>(0.5, 0.5));
    const auto lattice = patterns::FibonacciLattice{}(13, 0);
    (void)transform_pattern(lattice, Baker{});
    (void)transform_pattern(lattice.view(), TanhSinh());
    (void)transformed_generator(patterns::Sobol<3>{1}, Sidi(2))(8, 0);
    (void)decay(baker, 1, 4);
    (void)decay(polynomial, 1, 4, 16);
    (void)decay(sidi, 1, 3);
    (void)fit_decay(shell_maxima(sampled<2>(baker, 4), 1, 4), 1);
  }
  sampler(samplers::SobolSampler(1));
  sampler(samplers::Pmj02Sampler(1));
  sampler(samplers::HaltonSampler(1));
  sampler(samplers::LatticeSampler(1));
  sampler(samplers::PoissonSampler(1));
  sampler(samplers::JitteredSampler(4, 1));
  sampler(samplers::ZOrder<samplers::SobolSampler>(samplers::SobolSampler(1), 16));

#if __has_include(<nlohmann/json.hpp>)
  std::stringstream json;
  write_sweep_json(json, read_sweep_json(json));
#endif
}

}  // namespace
