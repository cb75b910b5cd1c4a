# SPDX-License-Identifier: MIT
find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(FREQMC_TESTS
  test_core
  test_patterns
  test_integrands
  test_spectrum_direct
  test_aliasing
  # The renderer samplers (patterns/) and the per-pixel query API (samplers/).
  test_sobol
  test_halton_lattice
  test_multi_jittered
  test_blue_noise
  test_pixel_samplers
  test_random_families
  # The unit-square test functions of the progressive-sampling papers.
  test_unit_square
  # Gauss–Legendre as importance sampling of the boundary (Durand 2011 §4).
  test_boundary_sampling
  # Smooth integrands that are not periodic: the boundary part, Genz's families.
  test_nonperiodic
  test_boundary_aliasing
  test_digests
  test_pixel_assert
  test_pixel_contract
  test_draws
  test_image
  test_image_scenes
  test_image_structure
  test_progressive_sweep
  # Point files (io/): UTK, PSA, CSV and .npy.
  test_point_files
  # Discrepancies and (t, m, s)-net checks (analysis/discrepancy.hpp, analysis/nets.hpp).
  test_discrepancy
  test_nets)
# The FFT-based parts, when FFTW3 was found.
if(TARGET freqmc::fftw)
  list(APPEND FREQMC_TESTS test_fftw test_spectrum_fast test_power_variance test_convergence test_image_analysis
    test_periodizing)
  # Regenerates include/freqmc/spectrum/kernel_table.hpp (16 s; not part of the suite):
  #   cmake --build build --target kernel_error_table && build/tests/kernel_error_table > …
  add_executable(kernel_error_table EXCLUDE_FROM_ALL tools/kernel_error_table.cpp)
  target_link_libraries(kernel_error_table PRIVATE freqmc::freqmc)
  target_compile_options(kernel_error_table PRIVATE -O3)
endif()
foreach(name IN LISTS FREQMC_TESTS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE freqmc::freqmc freqmc_project_options Catch2::Catch2WithMain)
  if(name MATCHES "^test_(fftw|spectrum_fast|power_variance|convergence|image_analysis|periodizing)$")
    target_link_libraries(${name} PRIVATE freqmc::fftw)
  endif()
  # One ctest test per TEST_CASE. A name that the Catch command line would split
  # (',' is escaped, ';' and '[' are not: keep them out of names) matches nothing, and
  # Catch then exits 0: FAIL_REGULAR_EXPRESSION turns that into a failure.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No tests ran")
endforeach()
# The AVX2 paths (PMJ02's gathered walks), which the suite's default flags leave out:
# test_multi_jittered again with -mavx2, when this compiler takes it and this CPU runs it.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs([=[
#include <immintrin.h>
int main() {
  const __m256i v = _mm256_set1_epi32(3);
  return _mm256_extract_epi32(_mm256_add_epi32(v, v), 7) == 6 ? 0 : 1;
}]=] FREQMC_HOST_RUNS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  # A build whose own flags already give AVX2 (-march=native on an AVX2 CPU) compiles
  # test_multi_jittered with those paths: a second binary would repeat it.
  include(CheckCXXSourceCompiles)
  check_cxx_source_compiles([=[
#if !defined(__AVX2__)
#error "not an AVX2 build"
#endif
int main() { return 0; }]=] FREQMC_BUILD_IS_AVX2)
  if(FREQMC_HOST_RUNS_AVX2 AND NOT FREQMC_BUILD_IS_AVX2)
    add_executable(test_multi_jittered_avx2 test_multi_jittered.cpp)
    target_link_libraries(test_multi_jittered_avx2 PRIVATE freqmc::freqmc freqmc_project_options Catch2::Catch2WithMain)
    target_compile_options(test_multi_jittered_avx2 PRIVATE -mavx2)
    catch_discover_tests(test_multi_jittered_avx2 TEST_PREFIX "test_multi_jittered_avx2: " PROPERTIES TIMEOUT 600
                         FAIL_REGULAR_EXPRESSION "No tests ran")
  endif()
endif()
# Catch2 and freqmc.hpp, parsed once for the test executables that share their flags
# (about half of each test's compile time). Not for those that define FREQMC_ASSERT
# before any include (test_pixel_assert, the sampler battery) or have flags of their own
# (test_determinism's OpenMP). FREQMC_TEST_PCH=OFF compiles every test from its sources.
option(FREQMC_TEST_PCH "Share precompiled Catch2 and freqmc.hpp between the tests" ON)
set(FREQMC_PCH_TESTS ${FREQMC_TESTS})
list(REMOVE_ITEM FREQMC_PCH_TESTS test_pixel_assert)
if(FREQMC_TEST_PCH)
  add_library(freqmc_tests_pch OBJECT tools/pch.cpp)
  target_link_libraries(freqmc_tests_pch PRIVATE freqmc::freqmc freqmc_project_options Catch2::Catch2)
  target_precompile_headers(freqmc_tests_pch PRIVATE <catch2/catch.hpp> <freqmc/freqmc.hpp>)
  foreach(name IN LISTS FREQMC_PCH_TESTS)
    target_precompile_headers(${name} REUSE_FROM freqmc_tests_pch)
  endforeach()
endif()
# .npy point files written by NumPy in several layouts (tests/tools/numpy_point_files.py)
# and read back by the library, value by value; skipped when python3 has no NumPy.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_executable(numpy_point_files tools/numpy_point_files.cpp)
  target_link_libraries(numpy_point_files PRIVATE freqmc::freqmc freqmc_project_options)
  add_test(NAME "point files: .npy written by NumPy"
    COMMAND sh -c "set -e; \"$0\" \"$1\" \"$2\"; \"$3\" \"$2\""
      ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/numpy_point_files.py
      ${CMAKE_CURRENT_BINARY_DIR}/numpy_point_files.d $<TARGET_FILE:numpy_point_files>)
  set_tests_properties("point files: .npy written by NumPy" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# Determinism in every calling context: built with OpenMP whenever the compiler has it
# (whatever FREQMC_OPENMP says), so that the README's test command runs the team cases.
if(TARGET freqmc::fftw)
  add_executable(test_determinism test_determinism.cpp)
  target_link_libraries(test_determinism PRIVATE freqmc::fftw freqmc_project_options Catch2::Catch2WithMain)
  find_package(OpenMP QUIET)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(test_determinism PRIVATE OpenMP::OpenMP_CXX)
  endif()
  catch_discover_tests(test_determinism TEST_PREFIX "test_determinism: " PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No tests ran")
endif()

# The bad-input battery (tests/battery/): every public entry point with bad or extreme
# inputs, each refused with freqmc::invalid_argument or answered correctly (battery.hpp).
if(TARGET freqmc::fftw)
  file(GLOB FREQMC_BATTERY CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/battery/test_battery_*.cpp")
  foreach(source IN LISTS FREQMC_BATTERY)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}")
    target_link_libraries(${name} PRIVATE freqmc::fftw freqmc_project_options Catch2::Catch2WithMain)
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    if(FREQMC_TEST_PCH AND NOT name STREQUAL "test_battery_samplers")
      target_precompile_headers(${name} REUSE_FROM freqmc_tests_pch)
    endif()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 300 FAIL_REGULAR_EXPRESSION "No tests ran")
  endforeach()
endif()

# The FFT tests again with libfftw3_threads: planning through fftw_make_planner_thread_safe.
if(TARGET freqmc::fftw_threads)
  add_executable(test_fftw_threads test_fftw.cpp)
  target_link_libraries(test_fftw_threads PRIVATE freqmc::fftw_threads freqmc_project_options Catch2::Catch2WithMain)
  catch_discover_tests(test_fftw_threads TEST_PREFIX "test_fftw_threads: " PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No tests ran")
endif()

# Misuse must not compile, and must say what to add: build each file of
# compile_fail/ and expect its message (the first line of the file, after "// expect: ").
file(GLOB FREQMC_COMPILE_FAIL CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp")
foreach(source IN LISTS FREQMC_COMPILE_FAIL)
  get_filename_component(name "${source}" NAME_WE)
  file(STRINGS "${source}" expect LIMIT_COUNT 1 REGEX "^// expect: ")
  string(REGEX REPLACE "^// expect: " "" expect "${expect}")
  add_executable(compile_fail_${name} EXCLUDE_FROM_ALL "${source}")
  target_link_libraries(compile_fail_${name} PRIVATE freqmc::freqmc)
  add_test(NAME "compile fails: ${name}"
    COMMAND ${CMAKE_COMMAND} --build "${CMAKE_BINARY_DIR}" --target compile_fail_${name})
  set_tests_properties("compile fails: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${expect}"
    RESOURCE_LOCK build_tree)
endforeach()
# The same harness compiles a correct use (so a failure above is the intended one).
add_executable(compile_ok EXCLUDE_FROM_ALL compile_ok.cpp)
target_link_libraries(compile_ok PRIVATE freqmc::freqmc)
add_test(NAME "compiles: correct use" COMMAND ${CMAKE_COMMAND} --build "${CMAKE_BINARY_DIR}" --target compile_ok)
set_tests_properties("compiles: correct use" PROPERTIES RESOURCE_LOCK build_tree)

# A renderer that only draws samples: the sequence and sampler headers with
# -fno-exceptions, warnings as errors, and no Eigen on the include path (only freqmc's).
add_test(NAME "compiles: samplers without Eigen or exceptions"
  COMMAND sh -c "\"$0\" -std=c++17 -O2 -fno-exceptions -Wall -Wextra -Wpedantic -Wshadow -Werror -I\"$1\" \"$2\" -o \"$3\" && \"$3\""
    ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/renderer_only.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/renderer_only)
set_tests_properties("compiles: samplers without Eigen or exceptions" PROPERTIES PASS_REGULAR_EXPRESSION "every value in")

# A project that adds freqmc by add_subdirectory or FetchContent gets its headers as -I,
# under its own warnings: every header, and the public templates instantiated, with
# -Wconversion -Wsign-conversion -Wshadow and the rest as errors, in C++17 and C++20
# (header_warnings.sh; about a minute per compiler).
if(TARGET freqmc::fftw)
  add_test(NAME "compiles: every header without warnings under -Wconversion"
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/header_warnings.sh ${CMAKE_CXX_COMPILER} c++17 c++20)
  set_tests_properties("compiles: every header without warnings under -Wconversion" PROPERTIES
    PASS_REGULAR_EXPRESSION "compile without warnings" TIMEOUT 600)
endif()

# Consumers: a tiny project using freqmc through find_package after install, and
# one through add_subdirectory.
set(consumer_build "${CMAKE_CURRENT_BINARY_DIR}/consumer")
add_test(NAME "consumer: find_package after install"
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${consumer_build}/find_package -DMODE=find_package
    -DCXX=${CMAKE_CXX_COMPILER}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake")
add_test(NAME "consumer: add_subdirectory"
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${consumer_build}/add_subdirectory -DMODE=add_subdirectory
    -DCXX=${CMAKE_CXX_COMPILER}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake")
if(EXISTS "${PROJECT_SOURCE_DIR}/.git")
  add_test(NAME "consumer: FetchContent from a local clone"
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${consumer_build}/fetch_content -DMODE=fetch_content
      -DCXX=${CMAKE_CXX_COMPILER}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake")
  set_tests_properties("consumer: FetchContent from a local clone" PROPERTIES TIMEOUT 600 LABELS consumer)
endif()
# Labelled: the consumers build with the compiler alone (not this build's flags), so a
# second build with the same compiler repeats them (.ci/run leaves them out there).
set_tests_properties("consumer: find_package after install" "consumer: add_subdirectory" PROPERTIES TIMEOUT 600
  LABELS consumer)

# ---- Slurm (tests/slurm/) ---------------------------------------------------------------
# A sweep sharded over a Slurm array and merged, on a single-node cluster the test starts
# and stops itself (munged, slurmctld, slurmd from a temporary directory; bench/slurm/).
# Skipped (exit 77) without root or without slurm-wlm and munge. `ctest -L slurm` runs it
# alone; FREQMC_KEEP_SLURM_TMP=1 keeps its directory (configuration, logs, outputs).
# The CLI's target must exist before this directory is added.
if(TARGET freqmc_cli)
  add_test(NAME "slurm: a sweep sharded over a 4-task array merges to a one-process run"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:freqmc_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties("slurm: a sweep sharded over a 4-task array merges to a one-process run" PROPERTIES
    LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# ---- Sweep JSON and fuzzing of the file readers (tests/fuzz/) --------------------------
# The JSON reader and writer (freqmc::json, when nlohmann-json was found) in the tests
# that use them.
if(TARGET freqmc::json)
  foreach(name test_convergence test_battery_analysis)
    if(TARGET ${name})
      target_link_libraries(${name} PRIVATE freqmc::json)
      target_compile_definitions(${name} PRIVATE FREQMC_HAVE_JSON)
    endif()
  endforeach()
endif()
# A seeded mutation loop over every file reader, in the suite: each mutated file is
# read back as a valid result or refused with freqmc::invalid_argument.
if(TARGET freqmc::fftw)
  add_executable(test_fuzz_readers fuzz/test_fuzz_readers.cpp)
  target_link_libraries(test_fuzz_readers PRIVATE freqmc::fftw freqmc_project_options Catch2::Catch2WithMain)
  target_compile_definitions(test_fuzz_readers PRIVATE
    FREQMC_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
  if(TARGET freqmc::json)
    target_link_libraries(test_fuzz_readers PRIVATE freqmc::json)
    target_compile_definitions(test_fuzz_readers PRIVATE FREQMC_HAVE_JSON)
  endif()
  catch_discover_tests(test_fuzz_readers TEST_PREFIX "test_fuzz_readers: " PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No tests ran")
endif()
# libFuzzer targets, one per reader (clang only; not part of ctest): see tests/fuzz/README.md.
option(FREQMC_BUILD_FUZZERS "Build the libFuzzer targets of the file readers (clang)" OFF)
if(FREQMC_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FREQMC_BUILD_FUZZERS needs clang (-fsanitize=fuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(FREQMC_FUZZERS)
  if(TARGET freqmc::fftw)
    list(APPEND FREQMC_FUZZERS fuzz_expected_power)
  endif()
  if(TARGET freqmc::json)
    list(APPEND FREQMC_FUZZERS fuzz_sweep_json)
  endif()
  list(APPEND FREQMC_FUZZERS fuzz_pfm fuzz_point_files)
  foreach(name IN LISTS FREQMC_FUZZERS)
    add_executable(${name} fuzz/${name}.cpp)
    if(name STREQUAL "fuzz_expected_power")
      target_link_libraries(${name} PRIVATE freqmc::fftw)
    elseif(name STREQUAL "fuzz_sweep_json")
      target_link_libraries(${name} PRIVATE freqmc::json)
    else()
      target_link_libraries(${name} PRIVATE freqmc::freqmc)
    endif()
    target_compile_options(${name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

# ---- The freqmc program (cli/), installed and run as a user runs it --------------------
if(TARGET freqmc_cli)
  set(cli_prefix "${CMAKE_CURRENT_BINARY_DIR}/cli-install")
  add_test(NAME "cli: cmake --install puts the freqmc program in a prefix"
    COMMAND ${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${cli_prefix}")
  set_tests_properties("cli: cmake --install puts the freqmc program in a prefix" PROPERTIES
    FIXTURES_SETUP freqmc_cli_installed TIMEOUT 120)
  add_executable(test_cli cli/test_cli.cpp)
  target_link_libraries(test_cli PRIVATE freqmc::fftw freqmc_project_options Catch2::Catch2WithMain)
  target_compile_definitions(test_cli PRIVATE FREQMC_INSTALLED_CLI="${cli_prefix}/bin/freqmc")
  target_include_directories(test_cli SYSTEM PRIVATE "${FREQMC_STB_INCLUDE}")
  catch_discover_tests(test_cli TEST_PREFIX "test_cli: " PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No tests ran"
    FIXTURES_REQUIRED freqmc_cli_installed)
  # The sessions the README and the manual show, run as shown.
  foreach(document "README.md|## The freqmc program" "docs/cli.md|## A session")
    string(REPLACE "|" ";" parts "${document}")
    list(GET parts 0 file)
    list(GET parts 1 heading)
    add_test(NAME "cli: the freqmc session of ${file} runs as shown"
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_session.sh" "${cli_prefix}/bin" "${PROJECT_SOURCE_DIR}/${file}" "${heading}")
    set_tests_properties("cli: the freqmc session of ${file} runs as shown" PROPERTIES
      FIXTURES_REQUIRED freqmc_cli_installed TIMEOUT 300 LABELS docs)
  endforeach()
endif()
