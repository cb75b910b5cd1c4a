# SPDX-License-Identifier: MIT
# Fails unless the README contains the example file verbatim.
file(READ "${README}" readme)
file(READ "${EXAMPLE}" example)
string(FIND "${readme}" "${example}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md's usage example differs from ${EXAMPLE}")
endif()
