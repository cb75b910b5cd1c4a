#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# What a renderer's build feels: CPU seconds (user + system, the least of 3 runs) to
# compile one translation unit that includes a part of freqmc, over an empty TU, with
# each compiler found (g++, clang++), -std=c++17 -O2.
#   bench/compile_time.sh            prints a table; exits 0
# The parts: the samplers alone (what a renderer that only draws includes, no Eigen),
# freqmc.hpp (everything but FFTW and the image error), fft.hpp (with the FFT module),
# image.hpp (freqmc.hpp and the image error of §3).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)

printf 'int main() { return 0; }\n' > "$work/empty.cpp"
cat > "$work/samplers.cpp" <<'CPP'
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>
int main() { return static_cast<int>(freqmc::samplers::SobolSampler(1).value(freqmc::samplers::Pixel::at(1, 2), 3, 4) * 2); }
CPP
printf '#include <freqmc/freqmc.hpp>\nint main() { return 0; }\n' > "$work/freqmc.cpp"
printf '#include <freqmc/fft.hpp>\nint main() { return 0; }\n' > "$work/fft.cpp"
printf '#include <freqmc/image.hpp>\nint main() { return 0; }\n' > "$work/image.cpp"

seconds() {  # compiler, source: the least of 3 runs of user + system time
  local best=""
  for _ in 1 2 3; do
    local t
    t=$( { TIMEFORMAT='%U %S'; time "$1" -std=c++17 -O2 -I"$here/include" $eigen -c "$2" -o "$work/out.o" >/dev/null 2>&1; } 2>&1 | awk '{print $1 + $2}')
    if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$t; fi
  done
  echo "$best"
}

printf '%-10s %-10s %10s %14s\n' compiler part seconds "over empty"
for cxx in g++ clang++; do
  command -v "$cxx" >/dev/null || continue
  empty=$(seconds "$cxx" "$work/empty.cpp")
  for part in samplers freqmc fft image; do
    t=$(seconds "$cxx" "$work/$part.cpp")
    printf '%-10s %-10s %10.2f %14.2f\n' "$cxx" "$part" "$t" "$(awk -v a="$t" -v b="$empty" 'BEGIN { print a - b }')"
  done
done
