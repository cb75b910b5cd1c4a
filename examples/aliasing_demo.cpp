// SPDX-License-Identifier: MIT
// The paper's thesis in one table: for each pattern × integrand, the error measured
// directly, I_N − I, next to the error computed from the spectra,
//   (Ŝ(0) − 1)·f̂(0) + Σ_{0<‖k‖∞≤K} f̂(k)·conj(Ŝ(k)),
// with the rigorous truncation bound where one exists. Writes the same as CSV.
//
//   aliasing_demo [out.csv]
#include <freqmc/freqmc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

using namespace freqmc;

namespace {

std::string format(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.3e", x);
  return buffer;
}

struct Row {
  std::string dimension, pattern, integrand;
  std::size_t points = 0;
  std::int64_t K = 0;
  double measured = 0, spectral = 0, dc_term = 0, worst_case = 0;
  double bound = -1;  // −1: no finite bound exists
  double gap = 0;         // |measured − spectral|
  double coarse_gap = 0;  // the same with K/16: how the partial sums converge
  std::string verdict;
};

template <int Dim>
struct Case {
  std::string name;
  SamplingPattern<Dim> pattern;
};

template <int Dim, class F>
void analyse(std::vector<Row>& rows, const std::vector<Case<Dim>>& cases, const std::string& name, const F& f,
             std::int64_t K) {
  const FrequencyGrid<Dim> grid(K);
  const Spectrum<Dim> coefficients = integrand_spectrum(f, grid);  // f̂ once, reused for every pattern
  std::optional<double> tail;
  if constexpr (has_tail_bound_v<F>) tail = f.tail_bound(K);
  for (const auto& c : cases) {
    Row r;
    r.dimension = std::to_string(Dim) + "-D";
    r.pattern = c.name;
    r.integrand = name;
    r.points = c.pattern.size();
    r.K = K;
    r.measured = integration_error(c.pattern, f);
    const AliasingError e = aliasing_error(c.pattern, direct_spectrum(c.pattern, grid), coefficients, tail);
    r.spectral = e.value;
    r.dc_term = e.dc_term;
    r.worst_case = e.worst_case;
    r.gap = std::abs(r.measured - r.spectral);
    r.coarse_gap = std::abs(r.measured - e.partial_sums[static_cast<std::size_t>(K / 16)]);
    // rounding_bound (1e-13·Σ|w_i|·Σ|f̂(k)|) also covers the measured error's few-ulp rounding.
    if (e.bounded()) {
      r.bound = *e.truncation_bound + e.rounding_bound;
      r.verdict = r.gap <= r.bound ? "equal, within the bound" : "DISAGREE";
    } else {
      r.verdict = "limit of partial sums: gap " + format(r.coarse_gap).substr(1) + " at K/16";
    }
    rows.push_back(r);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string csv_path = argc > 1 ? argv[1] : "aliasing_table.csv";
  std::vector<Row> rows;

  // 1-D: 32 points each.
  using IS = patterns::Importance<patterns::LinearDensity, patterns::Jittered<1>>;
  const patterns::LinearDensity ramp(0.6);
  const std::vector<Case<1>> one = {
      {"regular (trapezoid)", patterns::regular_grid<1>(32)},
      {"regular + random shift", patterns::CranleyPatterson<patterns::Regular<1>>{{}, 1}(32, 0)},
      {"Poisson (random)", patterns::Poisson<1>{1}(32, 0)},
      {"jittered", patterns::Jittered<1>{1}(32, 0)},
      {"Latin hypercube", patterns::LatinHypercube<1>{1}(32, 0)},
      {"Simpson", patterns::simpson(32)},
      {"Gauss-Legendre", patterns::gauss_legendre(32)},
      {"importance, unnormalized", IS{ramp, patterns::ImportanceWeights::unnormalized, {1}}(32, 0)},
      {"importance, self-normalized", IS{ramp, patterns::ImportanceWeights::self_normalized, {1}}(32, 0)}};
  analyse<1>(rows, one, "trigonometric, band 24", integrands::TrigonometricPolynomial<1>::random(24, 1, 0.5), 64);
  analyse<1>(rows, one, "band at the rate: cos(2pi 32x)",
             integrands::TrigonometricPolynomial<1>(0.0, {{{32}, {0.5, 0.0}}}), 64);
  analyse<1>(rows, one, "Gaussian, sigma 0.05", integrands::Gaussian<1>::isotropic(Point<1>(0.37), 0.05), 64);
  analyse<1>(rows, one, "natural signal |k|^-1", integrands::power_law<1>(1.0, 64, 1, 0.1), 64);
  analyse<1>(rows, one, "box [0.3141, 0.7777)", integrands::Box(0.3141, 0.7777), 65536);

  // 2-D: 64 points each.
  const std::vector<Case<2>> two = {
      {"regular 8x8", patterns::regular_grid<2>(8)},
      {"regular + random shift", patterns::CranleyPatterson<patterns::Regular<2>>{{}, 1}(64, 0)},
      {"Poisson (random)", patterns::Poisson<2>{1}(64, 0)},
      {"jittered 8x8", patterns::Jittered<2>{1}(64, 0)},
      {"Latin hypercube", patterns::LatinHypercube<2>{1}(64, 0)},
      {"Simpson x Simpson", patterns::product(patterns::simpson(8), patterns::simpson(8))},
      {"Gauss x Gauss", patterns::product(patterns::gauss_legendre(8), patterns::gauss_legendre(8))}};
  Eigen::Matrix2d covariance;
  covariance << 0.006, -0.002, -0.002, 0.003;
  analyse<2>(rows, two, "trigonometric, band 6", integrands::TrigonometricPolynomial<2>::random(6, 2, 0.5), 12);
  analyse<2>(rows, two, "anisotropic Gaussian", integrands::Gaussian<2>(Point<2>(0.1, 0.8), covariance), 32);
  analyse<2>(rows, two, "natural signal |k|^-1", integrands::power_law<2>(1.0, 12, 2, 0.05), 12);
  analyse<2>(rows, two, "disk r = 0.27", integrands::Disk(Point<2>(0.43, 0.61), 0.27), 1024);

  std::printf("freqmc: the integration error is the aliasing at DC\n");
  std::printf("  measured  = sum_i w_i f(x_i) - I\n");
  std::printf("  spectral  = (S(0) - 1) f(0) + sum_{0 < |k|inf <= K} f^(k) conj(S^(k))\n");
  std::printf("  bound     = sum_i |w_i| * sum_{|k|inf > K} |f^(k)| + rounding   (none where that sum\n");
  std::printf("              diverges: discontinuous integrands, whose spectral error is only a limit)\n\n");
  std::string last;
  for (const Row& r : rows) {
    const std::string group = r.dimension + "  " + r.integrand;
    if (group != last) {
      std::printf("%s\n  %-28s %4s %6s  %-11s %-11s %-10s %-10s  %s\n", group.c_str(), "pattern", "N", "K",
                  "measured", "spectral", "|gap|", "bound", "agreement");
      last = group;
    }
    const std::string bound = r.bound < 0 ? "none" : format(r.bound).substr(1);
    std::printf("  %-28s %4zu %6lld  %-11s %-11s %-10s %-10s  %s\n", r.pattern.c_str(), r.points,
                static_cast<long long>(r.K), format(r.measured).c_str(), format(r.spectral).c_str(),
                format(r.gap).substr(1).c_str(), bound.c_str(), r.verdict.c_str());
  }

  std::ofstream csv(csv_path);
  csv << "dimension,pattern,integrand,N,K,measured_error,spectral_error,dc_term,worst_case,truncation_bound,"
         "gap,gap_at_K_over_16,verdict\n";
  csv.precision(17);
  for (const Row& r : rows) {
    csv << r.dimension << ",\"" << r.pattern << "\",\"" << r.integrand << "\"," << r.points << ',' << r.K << ','
        << r.measured << ',' << r.spectral << ',' << r.dc_term << ',' << r.worst_case << ',';
    if (r.bound >= 0) csv << r.bound;
    csv << ',' << r.gap << ',' << r.coarse_gap << ",\"" << r.verdict << "\"\n";
  }
  std::printf("\nwrote %s (%zu rows)\n", csv_path.c_str(), rows.size());
  for (const Row& r : rows)
    if (r.verdict == "DISAGREE") return 1;
  return 0;
}
