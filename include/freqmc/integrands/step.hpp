// SPDX-License-Identifier: MIT
// freqmc/integrands/step.hpp — the former name of integrands/box.hpp (Box and step),
// kept so that includes of it still build.
#pragma once

#include "freqmc/integrands/box.hpp"
