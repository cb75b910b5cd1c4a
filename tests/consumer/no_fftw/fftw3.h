// SPDX-License-Identifier: MIT
// Stands first on the include path of the freqmc::freqmc consumer: freqmc.hpp must not
// include FFTW (GPL) at all.
#error "freqmc::freqmc reached for fftw3.h: the exact analyses must build without FFTW"
