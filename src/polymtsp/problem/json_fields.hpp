#pragma once
// Strict readers for numbers in suite files and solver parameters.
//
// nlohmann's get<int>() converts a JSON float with static_cast, which is undefined behaviour when
// the value does not fit (fuzz_suite found `"trials": 1e300`), and it quietly turns true into 1
// and -1 into 2^64 - 1 for unsigned fields. These readers accept only JSON integers (or, for
// json_number, any finite number) inside the stated limits and otherwise throw InputError naming
// the field.
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace polymtsp {

/// A JSON integer in [lo, hi]; `what` names the field in the error. Floats (even 3.0), booleans
/// and strings are refused.
int json_int(const nlohmann::json& v, const std::string& what, int lo, int hi);

/// A non-negative JSON integer that fits 64 bits (seeds).
uint64_t json_uint64(const nlohmann::json& v, const std::string& what);

/// Any finite JSON number (integer or float).
double json_number(const nlohmann::json& v, const std::string& what);

/// A JSON value as an error message shows it after "got": the value itself, cut to 40 characters
/// ("[1,\"x\"]", "3.5", "\"north\""), when it is small (at most 4 levels and 32 values deep);
/// otherwise its kind and size ("an array of 100000", "an object of 3 keys", "a string of 5000
/// bytes"). Never walks more of the value than that, so a value nested 10^5 deep (which dump()
/// would recurse through to a stack overflow) gives a one-line message.
std::string json_describe(const nlohmann::json& v);

/// obj[key] when it is a string; `fallback` when obj has no such key; otherwise InputError
/// "WHAT must be a string, got ..." (`what` names the field, e.g. "s.json: problem 'w': set").
std::string json_string(const nlohmann::json& obj, const char* key, const std::string& what, const std::string& fallback = "");

/// Parses a JSON document (plan, fleet, suite, frames file) strictly: besides malformed JSON
/// ("not valid JSON (...)"), nesting deeper than kMaxJsonDepth and an object that names a key twice are refused ("key \"depot\"
/// appears twice in one object"), where the parser would silently keep the last. Throws InputError with that reason alone; the
/// caller prefixes its file name.
nlohmann::json parse_json_document(const std::string& text);
/// Deepest nesting of arrays and objects parse_json_document accepts.
inline constexpr int kMaxJsonDepth = 64;

/// The first key of object `obj` that is not in `known` (none when all are): readers refuse it,
/// each in its own words, instead of ignoring a misspelt or newer field.
std::optional<std::string> unknown_key(const nlohmann::json& obj, std::initializer_list<const char*> known);

}  // namespace polymtsp
