#!/bin/sh
# SPDX-License-Identifier: MIT
# What a project that adds freqmc with add_subdirectory or FetchContent sees: freqmc's
# headers through -I (not -isystem), under its own warnings. Compiles, warnings as
# errors, one TU that includes every header of include/freqmc/ (the umbrellas freqmc.hpp
# and fft.hpp too) and then tests/header_warnings.cpp, which instantiates the public
# templates (a template's body warns only once instantiated). Eigen is a system header
# here (its warnings are not freqmc's); FFTW and nlohmann-json are found on the
# compiler's default path. Run by ctest for the compiler CMake was configured with.
#   usage: tests/header_warnings.sh CXX [STD ...]     (STD: c++17 unless given)
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 CXX [STD ...]" >&2
  exit 2
fi
cxx=$1
shift
[ $# -gt 0 ] || set -- c++17
tests=$(cd "$(dirname "$0")" && pwd)
include=$(dirname "$tests")/include
eigen=$(pkg-config --cflags-only-I eigen3 | sed 's/-I/-isystem /g; s/ *$//')
flags="-fsyntax-only -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# convergence_json.hpp needs nlohmann-json: left out, and said so, when it is absent.
have_json=yes
printf '#include <nlohmann/json.hpp>\n' | "$cxx" -x c++ -E - >/dev/null 2>&1 || have_json=no
count=0
for header in $(cd "$include" && find freqmc -name '*.hpp' | LC_ALL=C sort); do
  if [ "$header" = freqmc/analysis/convergence_json.hpp ] && [ "$have_json" = no ]; then
    echo "note: $header left out (no nlohmann/json.hpp on the include path)" >&2
    continue
  fi
  printf '#include <%s>\n' "$header"
  count=$((count + 1))
done >"$work/headers.cpp"
printf '#include "%s/header_warnings.cpp"\n' "$tests" >>"$work/headers.cpp"

status=0
for std in "$@"; do
  echo "+ $cxx -std=$std $flags -I$include $eigen headers.cpp ($count headers, header_warnings.cpp)"
  # shellcheck disable=SC2086  # $flags and $eigen are lists of options
  "$cxx" -std="$std" $flags -I"$include" $eigen "$work/headers.cpp" || status=1
done
if [ "$status" -ne 0 ]; then
  echo "freqmc's headers warn with $cxx (above)" >&2
  exit 1
fi
echo "$count headers and their instantiations compile without warnings: $cxx, $*"
