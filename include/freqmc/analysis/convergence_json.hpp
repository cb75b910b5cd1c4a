// SPDX-License-Identifier: MIT
// freqmc/analysis/convergence_json.hpp — sweep results as JSON, through nlohmann-json
// (CMake target freqmc::json). Kept apart from sweep_result.hpp and freqmc.hpp, so that
// code which does not read or write sweeps does not compile nlohmann/json.hpp.
//
//   {"cells": [
//   {"sampler": "jittered", "integrand": "disk", "N": 16, "seconds": 0.25,
//    "realizations": [0, 1, 2], "errors": [0.0012, -0.0031, 0.0007]},
//   …]}
//
// write_sweep_json writes one cell per line, integers as JSON integers and doubles in
// nlohmann's form that reads back to the same bits. read_sweep_json accepts any valid
// JSON of that schema (keys in any order, any white space) and refuses everything else
// with freqmc::invalid_argument, naming the place: syntax errors by line and column; a
// key repeated in an object, a missing or unknown key, a value of the wrong type, a
// negative or non-integer count (N, realizations), a number that is not finite or too
// large for a double, an empty or unsafe name, errors and realizations of different
// lengths, realizations that do not increase, and two cells of one key, by cell index
// and key (cells[3].realizations[7]).
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "freqmc/analysis/sweep_result.hpp"
#include "freqmc/core/error.hpp"

namespace freqmc {
namespace detail {

/// Where the parser is, from its callbacks: the cell, its key and the element of the
/// list under it, for messages about what the parser itself refuses (a number that
/// overflows has no line or column in nlohmann's message).
struct SweepJsonPlace {
  long cell = -1;         // index in "cells", −1 before the first
  std::string key;        // key in the current cell
  bool in_list = false;   // inside the cell's "realizations" or "errors"
  std::size_t element = 0;

  std::string describe() const {
    if (cell < 0) return "at the top level";
    std::string s = "in cells[" + std::to_string(cell) + "]";
    if (!key.empty()) s += "." + key;
    if (in_list) s += "[" + std::to_string(element) + "]";
    return s;
  }
};

/// nlohmann's message without its "[json.exception.…] " prefix.
inline std::string json_message(const nlohmann::json::exception& e) {
  std::string m = e.what();
  if (!m.empty() && m[0] == '[') {
    const std::size_t end = m.find("] ");
    if (end != std::string::npos) m.erase(0, end + 2);
  }
  return m;
}

/// The value as a count: a JSON integer ≥ 0 (no fraction, no exponent, within 64 bits).
inline std::uint64_t json_count(const nlohmann::json& v, const std::string& where) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer()) fail("sweep JSON: ", where, " = ", v.dump(), " is negative: it must be a count ≥ 0");
  if (v.is_number_float())
    fail("sweep JSON: ", where, " = ", v.dump(), " is not an integer: it must be a count (digits only, below 2^64)");
  fail("sweep JSON: ", where, " is ", v.type_name(), ", not an integer count");
}

/// The value as a finite double.
inline double json_number(const nlohmann::json& v, const std::string& where) {
  if (!v.is_number()) fail("sweep JSON: ", where, " is ", v.type_name(), ", not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail("sweep JSON: ", where, " = ", x, " is not finite");
  return x;
}

inline std::string json_name(const nlohmann::json& v, const std::string& where) {
  if (!v.is_string()) fail("sweep JSON: ", where, " is ", v.type_name(), ", not a string");
  const std::string name = v.get<std::string>();
  try {
    check_sweep_name(name);
  } catch (const invalid_argument& e) {
    rethrow_with(e, "sweep JSON: ", where);
  }
  return name;
}

}  // namespace detail

/// Writes a sweep's results (see above). Refuses a result that the reader would refuse:
/// a cell whose errors and realizations differ in length, realizations that do not
/// increase, values that are not finite, N = 0, unsafe names, two cells of one key.
/// @param out the stream.
/// @param result the sweep's results.
/// @pre every cell: names non-empty UTF-8 without quotes, backslashes or control
///      characters; N ≥ 1; as many errors as realizations; realizations strictly
///      increasing; errors finite; seconds finite and ≥ 0; no two cells of one (sampler,
///      integrand, N) (throws freqmc::invalid_argument).
/// @pre the stream takes the text (throws freqmc::invalid_argument).
inline void write_sweep_json(std::ostream& out, const SweepResult& result) {
  std::set<std::tuple<std::string, std::string, std::uint64_t>> keys;
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    const SweepCell& c = result.cells[i];
    const std::string where = "sweep JSON: cells[" + std::to_string(i) + "]";
    for (const std::string* name : {&c.sampler, &c.integrand}) {
      try {
        detail::check_sweep_name(*name);
      } catch (const invalid_argument& e) {
        detail::rethrow_with(e, where);
      }
    }
    if (c.N == 0) detail::fail(where, ": N = 0");
    detail::check_sweep_cell(c, where);
    if (!keys.emplace(c.sampler, c.integrand, c.N).second) detail::fail(where, " repeats ", c.describe());
  }
  try {
    out << "{\"cells\": [";
    for (std::size_t i = 0; i < result.cells.size(); ++i) {
      const SweepCell& c = result.cells[i];
      nlohmann::ordered_json cell;
      cell["sampler"] = c.sampler;
      cell["integrand"] = c.integrand;
      cell["N"] = c.N;
      cell["seconds"] = c.seconds;
      cell["realizations"] = c.realizations;
      cell["errors"] = c.errors;
      out << (i ? ",\n" : "\n") << cell.dump();
    }
    out << "\n]}\n";
  } catch (const nlohmann::json::exception& e) {
    detail::fail("sweep JSON: ", detail::json_message(e));
  }
  if (!out) detail::fail("sweep JSON: could not write the result");
}

/// Reads what write_sweep_json writes, and any JSON of the same schema (see above).
/// @param in the stream.
/// @pre the input is valid JSON of the schema, whose cells keep write_sweep_json()'s
///      preconditions (throws freqmc::invalid_argument, naming the place).
/// @return the cells, sorted (SweepResult::sort()).
inline SweepResult read_sweep_json(std::istream& in) {
  using json = nlohmann::json;
  detail::SweepJsonPlace place;
  std::vector<std::set<std::string>> open_keys;  // the keys seen in each open object
  // Objects open at depth 0 (the top) and 2 (a cell), lists at depth 1 ("cells") and 3
  // (a cell's lists): anything nested deeper is refused as it opens, so that no input
  // builds a deep tree. A key seen twice in one object is refused (nlohmann would keep
  // the last one silently).
  const json::parser_callback_t callback = [&](int depth, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (depth >= 4) detail::fail("sweep JSON: ", place.describe(), ": a list or object nested deeper than the schema");
        if (event == E::object_start) {
          open_keys.emplace_back();
          if (depth == 2) ++place.cell, place.key.clear();
        } else if (depth == 3) {
          place.in_list = true, place.element = 0;
        }
        break;
      case E::object_end:
        open_keys.pop_back();
        if (depth == 2) place.key.clear();
        break;
      case E::array_end:
        if (depth == 3) place.in_list = false;
        break;
      case E::key: {
        const std::string key = parsed.get<std::string>();
        if (depth == 3) place.key = key, place.in_list = false;
        if (!open_keys.back().insert(key).second)
          detail::fail("sweep JSON: ", depth == 3 ? "cells[" + std::to_string(place.cell) + "]" : std::string("the top level"),
                       " has the key \"", key, "\" twice");
        break;
      }
      case E::value:
        if (depth == 4) ++place.element;
        break;
    }
    return true;
  };
  json document;
  try {
    document = json::parse(in, callback);
  } catch (const json::parse_error& e) {
    detail::fail("sweep JSON: ", detail::json_message(e));
  } catch (const json::exception& e) {
    detail::fail("sweep JSON: ", place.describe(), ": ", detail::json_message(e));
  }

  if (!document.is_object()) detail::fail("sweep JSON: the top level is ", document.type_name(), ", not an object {\"cells\": […]}");
  for (const auto& item : document.items())
    if (item.key() != "cells") detail::fail("sweep JSON: unknown key \"", item.key(), "\" at the top level");
  const auto list = document.find("cells");
  if (list == document.end()) detail::fail("sweep JSON: no key \"cells\" at the top level");
  if (!list->is_array()) detail::fail("sweep JSON: \"cells\" is ", list->type_name(), ", not a list");

  static const char* const schema[] = {"sampler", "integrand", "N", "seconds", "realizations", "errors"};
  SweepResult result;
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::size_t> seen;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& c = (*list)[i];
    const std::string where = "cells[" + std::to_string(i) + "]";
    if (!c.is_object()) detail::fail("sweep JSON: ", where, " is ", c.type_name(), ", not an object");
    for (const auto& item : c.items()) {
      bool known = false;
      for (const char* key : schema) known = known || item.key() == key;
      if (!known) detail::fail("sweep JSON: ", where, " has an unknown key \"", item.key(), "\"");
    }
    auto field = [&](const char* key) -> const json& {
      const auto it = c.find(key);
      if (it == c.end()) detail::fail("sweep JSON: ", where, " has no key \"", key, "\"");
      return *it;
    };
    SweepCell cell;
    cell.sampler = detail::json_name(field("sampler"), where + ".sampler");
    cell.integrand = detail::json_name(field("integrand"), where + ".integrand");
    cell.N = detail::json_count(field("N"), where + ".N");
    if (cell.N == 0) detail::fail("sweep JSON: ", where, ".N = 0: a pattern needs at least one point");
    cell.seconds = detail::json_number(field("seconds"), where + ".seconds");
    const json& realizations = field("realizations");
    const json& errors = field("errors");
    if (!realizations.is_array()) detail::fail("sweep JSON: ", where, ".realizations is ", realizations.type_name(), ", not a list");
    if (!errors.is_array()) detail::fail("sweep JSON: ", where, ".errors is ", errors.type_name(), ", not a list");
    cell.realizations.reserve(realizations.size());
    cell.errors.reserve(errors.size());
    for (std::size_t j = 0; j < realizations.size(); ++j)
      cell.realizations.push_back(detail::json_count(realizations[j], where + ".realizations[" + std::to_string(j) + "]"));
    for (std::size_t j = 0; j < errors.size(); ++j)
      cell.errors.push_back(detail::json_number(errors[j], where + ".errors[" + std::to_string(j) + "]"));
    detail::check_sweep_cell(cell, "sweep JSON: " + where);
    const auto [at, fresh] = seen.emplace(std::make_tuple(cell.sampler, cell.integrand, cell.N), i);
    if (!fresh) detail::fail("sweep JSON: ", where, " repeats the key of cells[", at->second, "], ", cell.describe());
    result.cells.push_back(std::move(cell));
  }
  result.sort();
  return result;
}

}  // namespace freqmc
