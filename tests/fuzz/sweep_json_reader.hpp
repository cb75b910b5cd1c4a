// SPDX-License-Identifier: MIT
// One input of the sweep JSON reader under fuzzing (the seeded mutation loop of
// test_fuzz_readers and the libFuzzer target fuzz_sweep_json): the reader either
// refuses it with freqmc::invalid_argument, or returns a result that the writer accepts
// and that reads back to the same bits. Anything else — another exception, a result
// that does not survive its own round trip — escapes as an exception other than
// freqmc::invalid_argument (std::logic_error for a mismatch).
#pragma once

#include <freqmc/analysis/convergence_json.hpp>

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fuzz {

enum class Outcome { loaded, refused };

inline bool same_cells(const freqmc::SweepResult& a, const freqmc::SweepResult& b) {
  if (a.cells.size() != b.cells.size()) return false;
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    const freqmc::SweepCell &x = a.cells[i], &y = b.cells[i];
    if (!x.same_key(y) || x.realizations != y.realizations || x.errors.size() != y.errors.size() ||
        std::memcmp(&x.seconds, &y.seconds, sizeof(double)) != 0)
      return false;
    if (!x.errors.empty() && std::memcmp(x.errors.data(), y.errors.data(), x.errors.size() * sizeof(double)) != 0)
      return false;
  }
  return true;
}

inline Outcome sweep_json(const std::string& text) {
  freqmc::SweepResult result;
  try {
    std::istringstream in(text);
    result = freqmc::read_sweep_json(in);
  } catch (const freqmc::invalid_argument&) {
    return Outcome::refused;
  }
  std::ostringstream out;
  freqmc::write_sweep_json(out, result);  // a result read is one the writer accepts
  std::istringstream again(out.str());
  if (!same_cells(freqmc::read_sweep_json(again), result))
    throw std::logic_error("a sweep result read from JSON does not read back to the same bits");
  return Outcome::loaded;
}

}  // namespace fuzz
