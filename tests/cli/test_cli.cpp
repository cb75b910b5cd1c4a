// SPDX-License-Identifier: MIT
// The installed `freqmc` program (cmake --install into the build tree, the fixture of
// these tests), run as a user runs it: files in every format, each command's outputs
// checked against the library computing the same thing here, and its exit codes.
#include <catch2/catch.hpp>

#include <freqmc/analysis/power.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/io/point_files.hpp>
#include <freqmc/io/point_pattern.hpp>
#include <freqmc/patterns/sobol.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#ifndef FREQMC_INSTALLED_CLI
#error "FREQMC_INSTALLED_CLI names the installed freqmc program"
#endif

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// A fresh directory for one test case.
struct Scratch {
  std::string dir;
  Scratch() {
    char name[] = "/tmp/freqmc-cli-XXXXXX";
    REQUIRE(mkdtemp(name) != nullptr);
    dir = name;
  }
  ~Scratch() { (void)std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string operator/(const std::string& file) const { return dir + "/" + file; }
  // Runs the installed program with `arguments` (a shell word list).
  Run run(const std::string& arguments) const {
    const std::string out = dir + "/.stdout", err = dir + "/.stderr";
    const std::string command = "cd '" + dir + "' && '" FREQMC_INSTALLED_CLI "' " + arguments + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    Run r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  // The files of the directory but the captured streams.
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    const std::string listing = dir + "/.listing";
    (void)std::system(("ls -A '" + dir + "' > '" + listing + "'").c_str());
    std::istringstream in(slurp(listing));
    for (std::string name; std::getline(in, name);)
      if (name[0] != '.') out.push_back(name);
    return out;
  }
};

// A CSV as rows of fields (no quoted commas in the files checked here).
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields(1);
    for (char c : line) {
      if (c == ',')
        fields.emplace_back();
      else if (c != '"')
        fields.back() += c;
    }
    rows.push_back(fields);
  }
  return rows;
}

// A PNG's pixels, decoded (stb_image), as RGB.
struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool has(unsigned char r, unsigned char g, unsigned char b) const {
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      if (rgb[i] == r && rgb[i + 1] == g && rgb[i + 2] == b) return true;
    return false;
  }
};

Picture picture(const std::string& path) {
  const std::string bytes = slurp(path);
  REQUIRE(bytes.size() > 8);
  REQUIRE(bytes.compare(1, 3, "PNG") == 0);
  Picture p;
  int channels = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &p.width, &p.height, &channels, 3);
  REQUIRE(data != nullptr);
  p.rgb.assign(data, data + static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height) * 3);
  stbi_image_free(data);
  return p;
}

const char* const kFormats[] = {"txt", "csv", "npy", "psa.txt"};

std::string format_option(const std::string& extension) {
  return extension == "psa.txt" ? " --format psa" : "";
}

}  // namespace

TEST_CASE("cli: every command has --help, and a bad command line exits 2", "[cli]") {
  Scratch s;
  for (const char* command : {"samplers", "generate", "spectrum", "error", "discrepancy", "net", "sweep", "merge", "plot"}) {
    const Run r = s.run(std::string(command) + " --help");
    INFO(command << ": " << r.err);
    CHECK(r.code == 0);
    CHECK(r.out.find("--") != std::string::npos);
  }
  CHECK(s.run("--help").out.find("exit codes") != std::string::npos);
  CHECK(s.run("").code == 2);
  CHECK(s.run("generate sobol_owen").code == 2);             // -n and -o missing
  CHECK(s.run("generate no_such_sampler -n 4 -o x.npy").code == 2);
  CHECK(s.run("sweep -s sobol_owen -f gaussian -n 16 -r 4:2 -o x.json").code == 2);
  CHECK(s.files().empty());
}

TEST_CASE("cli: generate writes the library's points, bit for bit, in every format", "[cli]") {
  Scratch s;
  const freqmc::patterns::Sobol<2> sobol{7, freqmc::SobolRandomization::owen};
  for (const std::string extension : kFormats) {
    const std::string file = "sobol." + extension;
    const Run r = s.run("generate sobol_owen --dim 2 -n 64 --realizations 3:6 --seed 7 -o " + file + format_option(extension));
    INFO(file << ": " << r.err);
    if (extension == "psa.txt") {
      // PSA's format holds one set per file: three are refused, and nothing is written.
      CHECK(r.code == 2);
      CHECK_FALSE(exists(s / file));
      continue;
    }
    REQUIRE(r.code == 0);
    const freqmc::PointSets sets = freqmc::read_point_sets(s / file);
    REQUIRE(sets.dimension == 2);
    REQUIRE(sets.points.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto p = sobol(64, 3 + k);
      for (std::size_t i = 0; i < 64; ++i)
        for (int j = 0; j < 2; ++j) REQUIRE(sets.points[k][2 * i + static_cast<std::size_t>(j)] == p.coordinate(j, i));
    }
  }
  // One set in PSA's format.
  const Run psa = s.run("generate sobol_owen -n 64 --realizations 3:4 --seed 7 --format psa -o one.txt");
  REQUIRE(psa.code == 0);
  freqmc::PointReadOptions read;
  read.format = freqmc::PointFormat::psa;
  const freqmc::PointSets one = freqmc::read_point_sets(s / "one.txt", read);
  REQUIRE(one.points.size() == 1);
  CHECK(one.points[0][5] == sobol(64, 3).coordinate(1, 2));
  // A pixel sampler: the samples of pixel (5, 9) are realization 5 + 2^32·9.
  REQUIRE(s.run("generate pixel_sobol -n 16 --pixel 5,9 --seed 3 -o pixel.npy").code == 0);
  REQUIRE(s.run("generate pixel_sobol -n 16 --image 6,10 --seed 3 -o image.npy").code == 0);
  CHECK(s.run("generate pixel_sobol -n 16 --pixel 5,9 -r 0:4 -o both.npy").code == 2);  // pixels are the sets
  CHECK_FALSE(exists(s / "both.npy"));
  const freqmc::PointSets pixel = freqmc::read_point_sets(s / "pixel.npy"), image = freqmc::read_point_sets(s / "image.npy");
  REQUIRE(image.points.size() == 60);
  CHECK(image.points[9 * 6 + 5] == pixel.points[0]);
  CHECK(image.points[0] != pixel.points[0]);
}

TEST_CASE("cli: spectrum is the mean periodogram of every set in the files, to its tolerance", "[cli]") {
  Scratch s;
  // Two files of different formats: the mean is over the sets of both.
  REQUIRE(s.run("generate jittered -n 256 --realizations 0:3 -o a.npy").code == 0);
  REQUIRE(s.run("generate jittered -n 256 --realizations 3:5 -o b.txt").code == 0);
  const Run r = s.run("spectrum a.npy b.txt -K 24 --tol 1e-9 -o out");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("5 sets in 2 files") != std::string::npos);
  // The exact mean periodogram, here from the direct sums.
  const freqmc::FrequencyGrid<2> grid(24);
  std::vector<double> exact(grid.size(), 0.0);
  for (const std::string file : {"a.npy", "b.txt"}) {
    const freqmc::PointSets sets = freqmc::read_point_sets(s / file);
    for (std::size_t k = 0; k < sets.points.size(); ++k) {
      const freqmc::PowerSpectrum<2> p = freqmc::periodogram(freqmc::point_set_pattern<2>(sets, k), grid);
      for (std::size_t f = 0; f < grid.size(); ++f) exact[f] += p[f] / 5.0;
    }
  }
  // |Ŝ − S| ≤ δ = tol·Σ|w_i| = 1e-9 and |S| ≤ 1, so |P̃ − P| ≤ (2δ + δ²)/Σw_i² = 256·(2δ + δ²)
  // per set, hence for the mean; 1e-13 more for the rounding of the exact sums.
  const double bound = 256 * (2e-9 + 1e-18) + 1e-13;
  const auto rows = csv_rows(slurp(s / "out.power.csv"));
  REQUIRE(rows.size() == grid.size() + 1);
  CHECK(rows[0] == std::vector<std::string>{"k0", "k1", "power", "standard_error"});
  double worst = 0;
  for (std::size_t f = 0; f < grid.size(); ++f) {
    const freqmc::Frequency<2> k = grid.frequency(f);
    REQUIRE(std::stoll(rows[f + 1][0]) == k[0]);
    REQUIRE(std::stoll(rows[f + 1][1]) == k[1]);
    worst = std::max(worst, std::abs(std::stod(rows[f + 1][2]) - exact[f]));
  }
  CHECK(worst <= bound);
  // Radial profile: ring means are means of the exact values over the ring.
  const auto radial = csv_rows(slurp(s / "out.radial.csv"));
  REQUIRE(radial.size() == 25);
  CHECK(radial[0] == std::vector<std::string>{"radius", "mean", "variance", "anisotropy_db", "count"});
  double ring5 = 0;
  int count5 = 0;
  for (std::size_t f = 0; f < grid.size(); ++f) {
    const freqmc::Frequency<2> k = grid.frequency(f);
    const double r = std::sqrt(static_cast<double>(k[0] * k[0] + k[1] * k[1]));
    if (r >= 5 && r < 6) ring5 += exact[f], ++count5;
  }
  CHECK(std::stoi(radial[6][4]) == count5);
  CHECK(std::abs(std::stod(radial[6][1]) - ring5 / count5) <= bound);
  // The pictures: the heat map holds a square per frequency, DC left grey (it carries
  // no power of its own) and the rest on the colour ramp; the charts draw their line.
  const Picture map = picture(s / "out.power.png");
  CHECK(map.width >= 49);
  CHECK(map.height >= 49);
  CHECK(map.has(128, 128, 128));
  for (const char* chart : {"out.radial.png", "out.anisotropy.png"}) {
    INFO(chart);
    const Picture p = picture(s / chart);
    CHECK(p.has(31, 119, 180));  // the first series' colour
  }
}

TEST_CASE("cli: error gives the measured error, the aliasing at DC and its bound per set", "[cli]") {
  Scratch s;
  // A regular 16 × 16 grid integrates a trigonometric polynomial of band 15 exactly (its
  // aliases lie at multiples of 16); random points do not.
  REQUIRE(s.run("generate regular -n 256 -o grid.csv").code == 0);
  REQUIRE(s.run("generate independent -n 256 --realizations 0:4 -o random.npy").code == 0);
  const Run grid = s.run("error grid.csv --integrand trig:band=15,seed=4 -o grid_error.csv");
  INFO(grid.err);
  REQUIRE(grid.code == 0);
  const auto g = csv_rows(slurp(s / "grid_error.csv"));
  REQUIRE(g.size() == 2);
  CHECK(g[0] == std::vector<std::string>{"file", "set", "N", "measured_error", "spectral_error", "dc_term", "gap", "bound",
                                         "within_bound"});
  // Rounding only: 256 values of a polynomial with coefficients ≤ 1, summed.
  CHECK(std::abs(std::stod(g[1][3])) < 1e-12);
  CHECK(g[1][8] == "yes");
  const Run random = s.run("error random.npy --integrand gaussian:sigma=0.05,cx=0.3,cy=0.6 -o random_error.csv");
  INFO(random.err);
  REQUIRE(random.code == 0);
  CHECK(random.out.find("4 of 4 bounded sets within their bound") != std::string::npos);
  const auto e = csv_rows(slurp(s / "random_error.csv"));
  REQUIRE(e.size() == 5);
  // The measured error of set k, here from the library.
  const freqmc::PointSets sets = freqmc::read_point_sets(s / "random.npy");
  const auto f = freqmc::integrands::Gaussian<2>::isotropic(freqmc::Point<2>(0.3, 0.6), 0.05);
  for (std::size_t k = 0; k < 4; ++k) {
    const double measured = freqmc::integration_error(freqmc::point_set_pattern<2>(sets, k), f);
    CHECK(std::stod(e[k + 1][3]) == measured);
    CHECK(std::abs(measured) > 1e-6);  // random points do not integrate it exactly
    CHECK(e[k + 1][8] == "yes");
  }
}

TEST_CASE("cli: a malformed file is refused with exit code 3, naming the file, line and column", "[cli]") {
  Scratch s;
  std::ofstream(s / "bad.txt") << "0.1 0.2\n0.3 0.4\n0.5 1.5\n";
  const Run r = s.run("spectrum bad.txt -o out");
  CHECK(r.code == 3);
  CHECK(r.err.find("bad.txt") != std::string::npos);
  CHECK(r.err.find("3") != std::string::npos);
  CHECK_FALSE(exists(s / "out.power.csv"));
  std::ofstream(s / "ragged.csv") << "x,y\n0.1,0.2\n0.3\n";
  const Run ragged = s.run("error ragged.csv");
  CHECK(ragged.code == 3);
  CHECK(ragged.err.find("ragged.csv") != std::string::npos);
  CHECK(s.run("spectrum missing.npy -o out").code == 3);
}

TEST_CASE("cli: sweep shards merge to the bits of one run, and a gap is refused by name", "[cli]") {
  Scratch s;
  const std::string plan = "sweep --dim 2 -s sobol_owen,independent -f disks,gaussian:sigma=0.1 -n 2^4:2^8 -r 0:12";
  REQUIRE(s.run(plan + " -o whole.json").code == 0);
  for (int i = 0; i < 3; ++i)
    REQUIRE(s.run(plan + " --shard " + std::to_string(i) + "/3 -o shard" + std::to_string(i) + ".json").code == 0);
  const Run merged = s.run("merge shard2.json shard0.json shard1.json -o merged.json");
  INFO(merged.err);
  REQUIRE(merged.code == 0);
  // Equal but for the times.
  const auto without_seconds = [](std::string text) {
    std::string out;
    for (std::size_t at = 0;;) {
      const std::size_t key = text.find("\"seconds\":", at);
      if (key == std::string::npos) return out + text.substr(at);
      out += text.substr(at, key - at);
      at = text.find(',', key) + 1;
    }
  };
  const std::string whole = slurp(s / "whole.json");
  REQUIRE(whole.find("\"seconds\":") != std::string::npos);
  CHECK(without_seconds(slurp(s / "merged.json")) == without_seconds(whole));
  // A missing shard: exit 5, the missing realizations named, nothing written.
  const Run gap = s.run("merge shard0.json shard2.json -o gap.json");
  CHECK(gap.code == 5);
  CHECK(gap.err.find("missing 4 … 7") != std::string::npos);
  CHECK_FALSE(exists(s / "gap.json"));
  // A shard of another plan, and overlapping shards, are refused.
  REQUIRE(s.run("sweep --dim 2 -s sobol_owen,independent -f disks,gaussian:sigma=0.1 -n 2^4:2^8 -r 0:12 --seed 2 "
                "--shard 1/3 -o other.json")
              .code == 0);
  CHECK(s.run("merge shard0.json other.json shard2.json -o x.json").code == 3);
  CHECK(s.run("merge whole.json shard1.json -o x.json").code == 3);
  CHECK_FALSE(exists(s / "x.json"));
}

TEST_CASE("cli: plot draws a sweep's variance against N and fits its rates", "[cli]") {
  Scratch s;
  // Random points: the variance of the estimate is σ²/N, rate 1.
  REQUIRE(s.run("sweep -s independent,sobol_owen -f gaussian:sigma=0.1 -n 2^4:2^10 -r 0:400 -o sweep.json").code == 0);
  const Run r = s.run("plot sweep.json -o plots --fit-from 16");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Picture plot = picture(s / "plots/gaussian_sigma_0.1_variance.png");
  CHECK(plot.has(31, 119, 180));  // independent
  CHECK(plot.has(255, 127, 14));  // sobol_owen
  const auto rates = csv_rows(slurp(s / "plots/rates.csv"));
  REQUIRE(rates.size() == 3);
  CHECK(rates[0][0] == "sampler");
  for (const auto& row : rates)
    if (row[0] == "independent") {
      // The fit's own 95 % interval must hold 1 (α = 0.05 that it does not, by chance).
      const double alpha = std::stod(row[2]), half_width = std::stod(row[3]);
      CHECK(std::abs(alpha - 1.0) <= half_width);
    } else if (row[0] == "sobol_owen") {
      CHECK(std::stod(row[2]) > 1.5);  // scrambled Sobol' converges faster than random points
    }
  const auto cells = csv_rows(slurp(s / "plots/cells.csv"));
  CHECK(cells.size() == 1 + 2 * 7);
}

TEST_CASE("cli: every sampler that `samplers` lists generates points in every dimension it is listed for", "[cli]") {
  Scratch s;
  for (int d = 1; d <= 3; ++d) {
    const Run list = s.run("samplers --dim " + std::to_string(d));
    REQUIRE(list.code == 0);
    std::istringstream lines(list.out);
    std::size_t samplers = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("integrands", 0) == 0) break;  // the integrand families follow the samplers
      if (line.rfind("  ", 0) != 0) continue;
      const std::string name = line.substr(2, line.find(' ', 2) - 2);
      // 64 = 2^6 = 8^2 = 4^3: a valid N for the grids and the stratified samplers; the
      // Fibonacci lattice takes a Fibonacci number.
      const std::size_t n = name == "fibonacci_shifted" ? 55 : 64;
      const Run r = s.run("generate " + name + " --dim " + std::to_string(d) + " -n " + std::to_string(n) + " -o " + name + ".npy");
      INFO(name << " in " << d << "-D: " << r.err);
      REQUIRE(r.code == 0);
      // The quadratures carry their weights in the last column (and say so).
      freqmc::PointReadOptions read;
      read.weight_column = r.out.find("--weight-column") != std::string::npos;
      CHECK(read.weight_column == (name == "simpson" || name == "gauss_legendre"));
      const freqmc::PointSets sets = freqmc::read_point_sets(s / (name + ".npy"), read);
      CHECK(sets.dimension == d);
      REQUIRE(sets.points.size() == 1);
      const std::size_t points = sets.points[0].size() / static_cast<std::size_t>(d);
      CHECK(points == n);
      if (read.weight_column) {
        double sum = 0;
        for (const double w : sets.weights[0]) sum += w;
        CHECK(std::abs(sum - 1.0) < 1e-14);  // a quadrature of ∫1 = 1
      }
      ++samplers;
    }
    CHECK(samplers >= (d == 2 ? 25u : 19u));
  }
}

TEST_CASE("cli: spectrum, error, discrepancy and net read every format to the same results", "[cli]") {
  Scratch s;
  const char* const files[] = {"p.txt", "p.csv", "p.npy", "p.psa.txt"};
  REQUIRE(s.run("generate sobol_owen -n 256 --seed 5 -o p.txt").code == 0);
  REQUIRE(s.run("generate sobol_owen -n 256 --seed 5 -o p.csv").code == 0);
  REQUIRE(s.run("generate sobol_owen -n 256 --seed 5 -o p.npy").code == 0);
  REQUIRE(s.run("generate sobol_owen -n 256 --seed 5 --format psa -o p.psa.txt").code == 0);
  // Each command's CSV from each file, without its first column (the file's name).
  const auto body = [&](const std::string& path) {
    std::string out;
    for (const auto& row : csv_rows(slurp(path))) {
      for (std::size_t i = 1; i < row.size(); ++i) out += row[i] + ",";
      out += "\n";
    }
    return out;
  };
  std::map<std::string, std::string> first;
  for (const std::string file : files) {
    INFO(file);
    const std::string format = file == std::string("p.psa.txt") ? " --format psa" : "";
    REQUIRE(s.run("spectrum " + file + format + " -K 16 -o " + file + ".spectrum").code == 0);
    REQUIRE(s.run("error " + file + format + " -f gaussian:sigma=0.07 -o " + file + ".error.csv").code == 0);
    REQUIRE(s.run("discrepancy " + file + format + " -o " + file + ".discrepancy.csv").code == 0);
    const Run net = s.run("net " + file + format);
    CHECK(net.code == 0);  // Owen-scrambled Sobol': a (0, 8, 2)-net
    CHECK(net.out.find("form a (0, 8, 2)-net in base 2") != std::string::npos);
    const std::map<std::string, std::string> outputs = {
        {"power", slurp(s / (file + ".spectrum.power.csv"))},
        {"radial", slurp(s / (file + ".spectrum.radial.csv"))},
        {"error", body(s / (file + ".error.csv"))},
        {"discrepancy", body(s / (file + ".discrepancy.csv"))}};
    for (const auto& [what, text] : outputs) {
      INFO(what);
      CHECK(text.size() > 40);
      if (first.count(what) == 0) first[what] = text;
      CHECK(text == first[what]);
    }
  }
}

TEST_CASE("cli: discrepancy agrees with the 1-D star discrepancy of sorted points", "[cli]") {
  Scratch s;
  REQUIRE(s.run("generate independent --dim 1 -n 100 -r 0:3 -o x.npy").code == 0);
  const Run r = s.run("discrepancy x.npy --kind l2star --kind wraparound -K 4096 -o d.csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = csv_rows(slurp(s / "d.csv"));
  REQUIRE(rows.size() == 4);
  CHECK(rows[0][3] == "l2star");
  const freqmc::PointSets sets = freqmc::read_point_sets(s / "x.npy");
  for (std::size_t k = 0; k < 3; ++k) {
    // Warnock's formula in 1-D: D*² = 1/(12N²) + (1/N) Σ_i (x_(i) − (2i − 1)/(2N))².
    std::vector<double> x = sets.points[k];
    std::sort(x.begin(), x.end());
    const double N = static_cast<double>(x.size());
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double d = x[i] - (2.0 * static_cast<double>(i) + 1.0) / (2 * N);
      sum += d * d;
    }
    const double star = std::sqrt(1 / (12 * N * N) + sum / N);
    // D² to within 1e-13 (both are sums of 100 terms of size ≤ 1, in double): D to
    // within 1e-13/(2D).
    CHECK(std::abs(std::stod(rows[k + 1][3]) - star) <= 1e-13 / (2 * star));
    CHECK(rows[k + 1].back() == "yes");  // the wrap-around closed form within the spectral interval
  }
}

TEST_CASE("cli: net names the elementary intervals that fail, and exits 1", "[cli]") {
  Scratch s;
  REQUIRE(s.run("generate independent -n 64 -o random.csv").code == 0);
  const Run r = s.run("net random.csv --t 0 --list 3");
  CHECK(r.code == 1);
  CHECK(r.out.find("do not form a (0, 6, 2)-net") != std::string::npos);
  // Random points leave some box of each of the 7 shapes empty or doubled: every shape is named.
  for (int q = 0; q <= 6; ++q)
    CHECK(r.out.find("intervals 2^-" + std::to_string(q) + " x 2^-" + std::to_string(6 - q) + ":") != std::string::npos);
  // With t = 6 the whole square is the one interval: always a net.
  CHECK(s.run("net random.csv --t 6").code == 0);
  CHECK(s.run("net random.csv --m 5").code == 6);  // 64 points are not 2^5
}

TEST_CASE("cli: the progress bar is drawn on a terminal only, and --quiet silences the summary", "[cli]") {
  Scratch s;
  REQUIRE(s.run("generate independent -n 64 -r 0:50 -o p.npy").code == 0);
  // Not a terminal: no bar on stderr.
  const Run plain = s.run("spectrum p.npy -K 8 -o a");
  CHECK(plain.code == 0);
  CHECK(plain.err.empty());
  CHECK(plain.out.find("50 sets") != std::string::npos);
  CHECK(s.run("spectrum -q p.npy -K 8 -o b").out.empty());
  // A terminal (util-linux's script gives the program a pseudo-terminal): the bar.
  if (std::system("command -v script >/dev/null 2>&1") != 0) {
    WARN("no `script` program: the terminal case is not checked");
    return;
  }
  const std::string command = "cd '" + s.dir + "' && script -qec \"'" FREQMC_INSTALLED_CLI "' spectrum p.npy -K 8 -o c\" /dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string terminal;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) terminal.append(buffer, n);
  CHECK(pclose(pipe) == 0);
  CHECK(terminal.find("spectrum [") != std::string::npos);
  CHECK(terminal.find("/50") != std::string::npos);
  CHECK(terminal.find("50 sets") != std::string::npos);
  // With --quiet, nothing at all.
  const std::string quiet = "cd '" + s.dir + "' && script -qec \"'" FREQMC_INSTALLED_CLI "' spectrum -q p.npy -K 8 -o d\" /dev/null";
  pipe = popen(quiet.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string nothing;
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) nothing.append(buffer, n);
  CHECK(pclose(pipe) == 0);
  CHECK(nothing.find("spectrum") == std::string::npos);
}

TEST_CASE("cli: a sweep periodizes a non-periodic integrand: the baker's transform lifts a lattice's rate", "[cli]") {
  Scratch s;
  // exp(x + y) on a shifted Fibonacci lattice: Var ~ N^-2 raw (the seam's 1/|k|), N^-4
  // with the baker's transform (Hickernell 2002). Fitted from N = 233 over 32 shifts,
  // each rate within about ±0.2 (95 %): the difference, 2 expected, must exceed 1.2.
  const Run r = s.run("sweep -s fibonacci_shifted -f exp,exp@baker,quarter_disk -n 89,144,233,377,610,987,1597,2584,4181 -r 0:32 -o f.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(s.run("plot f.json -o p --fit-from 233").code == 0);
  std::map<std::string, double> alpha;
  for (const auto& row : csv_rows(slurp(s / "p/rates.csv")))
    if (row[0] == "fibonacci_shifted") alpha[row[1]] = std::stod(row[2]);
  REQUIRE(alpha.count("exp") == 1);
  REQUIRE(alpha.count("exp@baker") == 1);
  CHECK(alpha["exp"] > 1.5);
  CHECK(alpha["exp@baker"] - alpha["exp"] > 1.2);
  // error says when the tail is the boundary's (K = 64: the quarter disk's 513² coefficients
  // at its default K = 256 take a minute and more, each a Gauss–Legendre integral).
  REQUIRE(s.run("generate sobol_owen -n 256 -o q.npy").code == 0);
  const Run quarter = s.run("error q.npy -f quarter_disk -K 64");
  CHECK(quarter.code == 0);
  CHECK(quarter.out.find("the tail is the boundary's") != std::string::npos);
  CHECK(s.run("error q.npy -f gaussian").out.find("boundary") == std::string::npos);
  CHECK(s.run("sweep -s sobol_owen -f exp@nothing -n 16 -o x.json").code == 2);
  CHECK(s.run("sweep -s sobol_owen -f exp@poly99 -n 16 -o x.json").code == 2);
}
