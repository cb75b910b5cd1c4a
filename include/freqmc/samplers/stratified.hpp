// SPDX-License-Identifier: MIT
// freqmc/samplers/stratified.hpp — the Poisson and jittered samplers, each in a header
// of its own (poisson.hpp, jittered.hpp); kept so that includes of it still build.
#pragma once

#include "freqmc/samplers/jittered.hpp"
#include "freqmc/samplers/poisson.hpp"
