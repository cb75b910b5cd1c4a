// SPDX-License-Identifier: MIT
// freqmc/analysis/convergence.hpp — variance sweeps and convergence rates, in three
// headers: sweep.hpp (what a sweep runs, run_sweep), sweep_result.hpp (its cells,
// exact shard merging) and rate_fit.hpp (Var ∝ N^−α with a confidence interval).
// Sweep files in JSON are freqmc/analysis/convergence_json.hpp (target freqmc::json).
#pragma once

#include "freqmc/analysis/rate_fit.hpp"
#include "freqmc/analysis/sweep.hpp"
#include "freqmc/analysis/sweep_result.hpp"
