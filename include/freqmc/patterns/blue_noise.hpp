// SPDX-License-Identifier: MIT
// freqmc/patterns/blue_noise.hpp — the blue-noise patterns on the torus: Poisson disk
// (poisson_disk.hpp) and best candidate (best_candidate.hpp). Their expected power
// spectra are "blue": low inside a ring at |k| ≈ √N, flat at 1 far outside it.
#pragma once

#include "freqmc/patterns/best_candidate.hpp"
#include "freqmc/patterns/poisson_disk.hpp"
