#include "polymtsp/problem/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp {

namespace {
// Whether v has at most `budget` values and `depth` levels of arrays and objects (each value
// visited costs one unit of budget, so the walk is bounded whatever v holds).
bool small_json(const nlohmann::json& v, int depth, int& budget) {
  if (--budget < 0) return false;
  if (!v.is_structured()) return true;
  if (depth == 0) return false;
  for (const auto& child : v)
    if (!small_json(child, depth - 1, budget)) return false;
  return true;
}
}  // namespace

std::string json_string(const nlohmann::json& obj, const char* key, const std::string& what, const std::string& fallback) {
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  if (!it->is_string()) throw InputError(fmt::format("{} must be a string, got {}", what, json_describe(*it)));
  return it->get<std::string>();
}

nlohmann::json parse_json_document(const std::string& text) {
  // The keys seen in each open object, innermost last (arrays push nothing: their elements are
  // values, and an object inside one opens its own set).
  std::vector<std::set<std::string>> open;
  auto strict = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    // Copying or printing a JSON value recurses once per level: a value nested 10^5 deep
    // overflowed the stack (under ASan already in a copy the suite reader makes). No document of
    // this project nests beyond a few levels.
    if ((event == E::object_start || event == E::array_start) && depth >= kMaxJsonDepth)
      throw InputError(fmt::format("nests arrays and objects more than {} levels deep", kMaxJsonDepth));
    if (event == E::object_start) open.emplace_back();
    if (event == E::object_end) open.pop_back();
    if (event == E::key && !open.back().insert(parsed.get<std::string>()).second)
      throw InputError(fmt::format("key {} appears twice in one object", json_describe(parsed)));
    return true;
  };
  try {
    return nlohmann::json::parse(text, strict);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("not valid JSON ({})", e.what()));
  }
}

std::string json_describe(const nlohmann::json& v) {
  constexpr size_t kShown = 40;
  int budget = 32;
  if (v.is_string() && v.get_ref<const std::string&>().size() > 4 * kShown)
    return fmt::format("a string of {} bytes", v.get_ref<const std::string&>().size());
  if (small_json(v, 4, budget)) {
    const std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (s.size() <= kShown) return s;
    size_t cut = kShown;  // not inside a UTF-8 character: back up over its continuation bytes
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return s.substr(0, cut) + "...";
  }
  if (v.is_array()) return fmt::format("an array of {}", v.size());
  return fmt::format("an object of {} keys", v.size());
}

int json_int(const nlohmann::json& v, const std::string& what, int lo, int hi) {
  // Range check on the stored 64-bit value before narrowing, so no conversion can overflow.
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (hi >= 0 && u <= static_cast<uint64_t>(hi) && static_cast<int64_t>(u) >= lo) return static_cast<int>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<int64_t>();
    if (i >= lo && i <= hi) return static_cast<int>(i);
  }
  throw InputError(fmt::format("{} must be an integer in [{}, {}], got {}", what, lo, hi, json_describe(v)));
}

uint64_t json_uint64(const nlohmann::json& v, const std::string& what) {
  if (v.is_number_unsigned()) return v.get<uint64_t>();
  if (v.is_number_integer() && v.get<int64_t>() >= 0) return static_cast<uint64_t>(v.get<int64_t>());
  throw InputError(fmt::format("{} must be a non-negative integer, got {}", what, json_describe(v)));
}

double json_number(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number()) throw InputError(fmt::format("{} must be a number, got {}", what, json_describe(v)));
  const double d = v.get<double>();  // int64/uint64 -> double is always defined (may round)
  if (!std::isfinite(d)) throw InputError(fmt::format("{} must be finite, got {}", what, json_describe(v)));
  return d;
}

std::optional<std::string> unknown_key(const nlohmann::json& obj, std::initializer_list<const char*> known) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; })) return it.key();
  return std::nullopt;
}

}  // namespace polymtsp
