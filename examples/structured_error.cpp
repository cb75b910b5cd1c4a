// SPDX-License-Identifier: MIT
// Structured error (Durand 2011 §3): one motion-blurred scene rendered with every
// decorrelation of a per-pixel Sobol' sampler and with one joint Sobol' pattern over
// image × time, at 128² pixels × 4 samples. Writes structured_error.png into the
// directory given (one row per sampler: the estimate, the error image, and the error's
// power spectrum across pixels in dB over white noise's level, DC at the centre) and
// structured_error.csv, and prints what the spectra say: the shared sequence's error sits
// on a few frequencies (stripes), scrambles and shifts are white, z-order and the joint
// pattern blue.
//   structured_error [OUTPUT_DIR]
#include "images.hpp"

#include <freqmc/image.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr std::int64_t P = 128;
constexpr std::uint32_t N = 4;

using Panel = std::vector<unsigned char>;  // P × P RGB, rows from the top

void put(Panel& panel, std::int64_t x, std::int64_t y, std::array<unsigned char, 3> c) {
  const auto i = 3 * static_cast<std::size_t>((P - 1 - y) * P + x);  // y upward
  panel[i] = c[0];
  panel[i + 1] = c[1];
  panel[i + 2] = c[2];
}

Panel grey_panel(const std::vector<double>& image) {
  Panel p(static_cast<std::size_t>(3 * P * P));
  for (std::int64_t y = 0; y < P; ++y)
    for (std::int64_t x = 0; x < P; ++x) {
      const auto v = static_cast<unsigned char>(255 * std::clamp(image[static_cast<std::size_t>(y * P + x)], 0.0, 1.0));
      put(p, x, y, {v, v, v});
    }
  return p;
}

// Blue below zero, red above, white at zero; ±scale saturates.
Panel error_panel(const std::vector<double>& e, double scale) {
  Panel p(static_cast<std::size_t>(3 * P * P));
  for (std::int64_t y = 0; y < P; ++y)
    for (std::int64_t x = 0; x < P; ++x) {
      const double t = std::clamp(e[static_cast<std::size_t>(y * P + x)] / scale, -1.0, 1.0);
      const auto fade = static_cast<unsigned char>(255 * (1 - std::fabs(t)));
      put(p, x, y, t > 0 ? std::array<unsigned char, 3>{255, fade, fade} : std::array<unsigned char, 3>{fade, fade, 255});
    }
  return p;
}

// 10·log10(|Ê|²/white) from −20 dB to +20 dB on the ramp, ω = 0 at the centre.
Panel spectrum_panel(const freqmc::ErrorImageAnalysis<2>& a, double white) {
  Panel p(static_cast<std::size_t>(3 * P * P));
  for (std::int64_t w1 = 0; w1 < P; ++w1)
    for (std::int64_t w0 = 0; w0 < P; ++w0) {
      const double power = a.power[static_cast<std::size_t>(w1 * P + w0)];
      const double db = 10 * std::log10(std::max(power / white, 1e-30));
      put(p, (a.signed_frequency(w0) + P / 2 - 1 + P) % P, (a.signed_frequency(w1) + P / 2 - 1 + P) % P,
          examples::color((db + 20) / 40));
    }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace freqmc;
  const std::string dir = argc > 1 ? argv[1] : ".";
  // A bright bar of direction (1, 2) moving 0.4 of the image during the shutter, over two
  // moving waves.
  const auto scene = scene_sum(moving_box<2>({1, 2}, 0.3, 0.35, 0.4),
                               MovingTexture<2, 1>(0.3, {{{5, 3}, {2}, 0.15, 0.5}, {{-7, 11}, {-3}, 0.1, 1.0}}));
  const ImageSetup<2, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  const auto truth = reference_image(scene, setup);

  struct Row {
    const char* name;
    SamplingPattern<3> pattern;
  };
  const std::uint64_t seed = 7;
  std::vector<Row> rows;
  rows.push_back({"shared", image_pattern<2, 1>(samplers::SobolSampler(seed, samplers::Decorrelation::shared), P, N)});
  rows.push_back({"scramble", image_pattern<2, 1>(samplers::SobolSampler(seed, samplers::Decorrelation::scramble), P, N)});
  rows.push_back({"shift", image_pattern<2, 1>(samplers::SobolSampler(seed, samplers::Decorrelation::shift), P, N)});
  rows.push_back({"z-order", image_pattern<2, 1>(samplers::ZOrder(samplers::SobolSampler(seed), N, seed), P, N)});
  rows.push_back({"joint", patterns::Sobol<3>{}.with_seed(seed)(static_cast<std::size_t>(P * P * N))});

  // White noise's level: the mean power of the scrambled error (flat in expectation).
  std::vector<std::vector<double>> errors;
  for (const Row& r : rows) errors.push_back(error_image(scene, r.pattern, setup));
  const auto white_analysis = analyze_error_image<2>(errors[1], P);
  const double white = white_analysis.energy / static_cast<double>(P * P);
  const double scale = 3 * std::sqrt(white_analysis.energy);

  const std::size_t width = static_cast<std::size_t>(3 * P + 2 * 8), height = rows.size() * static_cast<std::size_t>(P + 8);
  std::vector<unsigned char> sheet(width * height * 3, 255);
  std::ofstream csv(dir + "/structured_error.csv");
  csv << "sampler,mean_square_error,low_frequency_over_white,strongest_1pct,neighbour_x,neighbour_y\n";
  std::printf("%-9s %12s %16s %14s %14s\n", "sampler", "image MSE", "low freq/white", "strongest 1%", "neighbour ρ");
  const double cutoff = P / 8.0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto a = analyze_error_image<2>(errors[r], P);
    std::vector<double> estimate(errors[r]);
    for (std::size_t j = 0; j < estimate.size(); ++j) estimate[j] += truth[j];
    std::size_t M = 0;
    for (std::size_t i = 0; i < a.power.size(); ++i) M += a.radius(i) <= cutoff ? 1 : 0;
    const double low = a.low_frequency_fraction(cutoff) / (static_cast<double>(M) / static_cast<double>(P * P));
    const double strongest = a.strongest_fraction(static_cast<std::size_t>(P * P / 100));
    std::printf("%-9s %12.3e %16.3f %14.3f %7.3f %6.3f\n", rows[r].name, a.energy, low, strongest,
                a.neighbour_correlation[0], a.neighbour_correlation[1]);
    csv << rows[r].name << ',' << a.energy << ',' << low << ',' << strongest << ',' << a.neighbour_correlation[0]
        << ',' << a.neighbour_correlation[1] << '\n';
    const Panel panels[3] = {grey_panel(estimate), error_panel(errors[r], scale), spectrum_panel(a, white)};
    for (int k = 0; k < 3; ++k)
      for (std::int64_t y = 0; y < P; ++y)
        for (std::int64_t x = 0; x < P; ++x)
          for (int c = 0; c < 3; ++c)
            sheet[3 * ((r * static_cast<std::size_t>(P + 8) + static_cast<std::size_t>(y)) * width +
                       static_cast<std::size_t>(k * (P + 8) + x)) +
                  static_cast<std::size_t>(c)] = panels[k][3 * static_cast<std::size_t>(y * P + x) + static_cast<std::size_t>(c)];
  }
  examples::write_rgb(dir + "/structured_error.png", static_cast<int>(width), static_cast<int>(height), sheet);
  std::printf("wrote %s/structured_error.png (rows: shared, scramble, shift, z-order, joint; columns: estimate, "
              "error, error spectrum in dB over white)\n",
              dir.c_str());
  return 0;
}
