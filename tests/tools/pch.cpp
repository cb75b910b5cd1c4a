// SPDX-License-Identifier: MIT
// The host of the tests' shared precompiled header (tests/CMakeLists.txt): compiles
// nothing of its own.
