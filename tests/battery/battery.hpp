// SPDX-License-Identifier: MIT
// The bad-input battery's harness. A battery case is one call of a public entry point
// with a bad or extreme input, and one of two expectations:
//   refuses(name, call, mentions…)  the call throws freqmc::invalid_argument, whose message
//                                   contains every string of `mentions` (the parameter
//                                   and, where it helps, the value); any other exception,
//                                   or a normal return, fails the case;
//   holds(name, call)               a legal extreme: the call returns true, a property
//                                   checked against an independent expectation (a closed
//                                   form, an oracle, an invariant), never a copied output;
//                                   any exception fails the case.
// The suite runs under AddressSanitizer and UndefinedBehaviorSanitizer in CI, so a case
// that reads or writes out of bounds, or overflows a signed integer, fails there too; a
// case that hangs fails by ctest's timeout. Each TEST_CASE ends with report(), which
// prints "battery <name>: N cases, r refused, h held" (summed in the issue note).
#pragma once

#include <freqmc/core/error.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <exception>
#include <initializer_list>
#include <new>
#include <string>
#include <utility>

namespace battery {

class Run {
 public:
  explicit Run(std::string name) : name_(std::move(name)) {}
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  /// The call must throw freqmc::invalid_argument, naming each of `mentions`.
  template <class Call>
  void refuses(const std::string& what, Call&& call, std::initializer_list<const char*> mentions = {}) {
    ++refused_cases_;
    try {
      call();
    } catch (const freqmc::invalid_argument& e) {
      const std::string message = e.what();
      for (const char* m : mentions)
        if (message.find(m) == std::string::npos)
          fail(what, "refused, but the message does not mention '" + std::string(m) + "': " + message);
      return;
    } catch (const std::bad_alloc&) {
      fail(what, "threw std::bad_alloc instead of freqmc::invalid_argument");
      return;
    } catch (const std::exception& e) {
      fail(what, std::string("threw another exception type: ") + e.what());
      return;
    } catch (...) {
      fail(what, "threw a non-standard exception");
      return;
    }
    fail(what, "was accepted (expected freqmc::invalid_argument)");
  }

  /// A legal extreme: the call must return true, without throwing.
  template <class Call>
  void holds(const std::string& what, Call&& call) {
    ++held_cases_;
    try {
      if (!call()) fail(what, "returned a wrong result");
    } catch (const std::exception& e) {
      fail(what, std::string("threw: ") + e.what());
    } catch (...) {
      fail(what, "threw a non-standard exception");
    }
  }

  int cases() const noexcept { return refused_cases_ + held_cases_; }
  int failures() const noexcept { return failures_; }

  /// Prints the counts and fails the TEST_CASE if any case failed.
  void report() {
    std::printf("battery %s: %d cases, %d refused, %d held, %d failed\n", name_.c_str(), cases(), refused_cases_,
                held_cases_, failures_);
    std::fflush(stdout);
    CHECK(failures_ == 0);
  }

 private:
  void fail(const std::string& what, const std::string& why) {
    ++failures_;
    FAIL_CHECK(name_ << " / " << what << ": " << why);
  }

  std::string name_;
  int refused_cases_ = 0, held_cases_ = 0, failures_ = 0;
};

}  // namespace battery
