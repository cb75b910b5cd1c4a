# SPDX-License-Identifier: MIT
# FindFFTW3 — FFTW 3 (http://www.fftw.org), which ships no usable CMake config on
# Debian. pkg-config gives hints; find_path/find_library do the work.
#
# Imported targets (each when found):
#   FFTW3::fftw3           double precision
#   FFTW3::fftw3_threads   its pthreads planner/executor (fftw_init_threads, …)
#   FFTW3::fftw3_omp       its OpenMP variant
#   FFTW3::fftw3f          single precision
# Result variables: FFTW3_FOUND, FFTW3_INCLUDE_DIR, FFTW3_LIBRARY, FFTW3_VERSION,
# FFTW3_<component>_FOUND for the components threads, omp, float.
# Components may be requested: find_package(FFTW3 COMPONENTS threads).

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PC_FFTW3 QUIET fftw3)
endif()

find_path(FFTW3_INCLUDE_DIR fftw3.h HINTS ${PC_FFTW3_INCLUDEDIR} ${PC_FFTW3_INCLUDE_DIRS})
find_library(FFTW3_LIBRARY NAMES fftw3 HINTS ${PC_FFTW3_LIBDIR} ${PC_FFTW3_LIBRARY_DIRS})
find_library(FFTW3_THREADS_LIBRARY NAMES fftw3_threads HINTS ${PC_FFTW3_LIBDIR} ${PC_FFTW3_LIBRARY_DIRS})
find_library(FFTW3_OMP_LIBRARY NAMES fftw3_omp HINTS ${PC_FFTW3_LIBDIR} ${PC_FFTW3_LIBRARY_DIRS})
find_library(FFTW3_FLOAT_LIBRARY NAMES fftw3f HINTS ${PC_FFTW3_LIBDIR} ${PC_FFTW3_LIBRARY_DIRS})
set(FFTW3_VERSION "${PC_FFTW3_VERSION}")

set(FFTW3_threads_FOUND FALSE)
set(FFTW3_omp_FOUND FALSE)
set(FFTW3_float_FOUND FALSE)
if(FFTW3_THREADS_LIBRARY)
  set(FFTW3_threads_FOUND TRUE)
endif()
if(FFTW3_OMP_LIBRARY)
  set(FFTW3_omp_FOUND TRUE)
endif()
if(FFTW3_FLOAT_LIBRARY)
  set(FFTW3_float_FOUND TRUE)
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(FFTW3
  REQUIRED_VARS FFTW3_LIBRARY FFTW3_INCLUDE_DIR
  VERSION_VAR FFTW3_VERSION
  HANDLE_COMPONENTS)

if(FFTW3_FOUND AND NOT TARGET FFTW3::fftw3)
  add_library(FFTW3::fftw3 UNKNOWN IMPORTED)
  set_target_properties(FFTW3::fftw3 PROPERTIES
    IMPORTED_LOCATION "${FFTW3_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FFTW3_INCLUDE_DIR}")
  if(FFTW3_threads_FOUND)
    find_package(Threads QUIET)
    add_library(FFTW3::fftw3_threads UNKNOWN IMPORTED)
    set_target_properties(FFTW3::fftw3_threads PROPERTIES
      IMPORTED_LOCATION "${FFTW3_THREADS_LIBRARY}"
      INTERFACE_LINK_LIBRARIES "FFTW3::fftw3;Threads::Threads")
  endif()
  if(FFTW3_omp_FOUND)
    add_library(FFTW3::fftw3_omp UNKNOWN IMPORTED)
    set_target_properties(FFTW3::fftw3_omp PROPERTIES
      IMPORTED_LOCATION "${FFTW3_OMP_LIBRARY}"
      INTERFACE_LINK_LIBRARIES "FFTW3::fftw3")
  endif()
  if(FFTW3_float_FOUND)
    add_library(FFTW3::fftw3f UNKNOWN IMPORTED)
    set_target_properties(FFTW3::fftw3f PROPERTIES
      IMPORTED_LOCATION "${FFTW3_FLOAT_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${FFTW3_INCLUDE_DIR}")
  endif()
endif()

mark_as_advanced(FFTW3_INCLUDE_DIR FFTW3_LIBRARY FFTW3_THREADS_LIBRARY FFTW3_OMP_LIBRARY FFTW3_FLOAT_LIBRARY)
