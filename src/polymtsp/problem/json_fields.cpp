#include "polymtsp/problem/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp {

int json_int(const nlohmann::json& v, const std::string& what, int lo, int hi) {
  // Range check on the stored 64-bit value before narrowing, so no conversion can overflow.
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (hi >= 0 && u <= static_cast<uint64_t>(hi) && static_cast<int64_t>(u) >= lo) return static_cast<int>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<int64_t>();
    if (i >= lo && i <= hi) return static_cast<int>(i);
  }
  throw InputError(fmt::format("{} must be an integer in [{}, {}], got {}", what, lo, hi, v.dump()));
}

uint64_t json_uint64(const nlohmann::json& v, const std::string& what) {
  if (v.is_number_unsigned()) return v.get<uint64_t>();
  if (v.is_number_integer() && v.get<int64_t>() >= 0) return static_cast<uint64_t>(v.get<int64_t>());
  throw InputError(fmt::format("{} must be a non-negative integer, got {}", what, v.dump()));
}

double json_number(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number()) throw InputError(fmt::format("{} must be a number, got {}", what, v.dump()));
  const double d = v.get<double>();  // int64/uint64 -> double is always defined (may round)
  if (!std::isfinite(d)) throw InputError(fmt::format("{} must be finite, got {}", what, v.dump()));
  return d;
}

std::optional<std::string> unknown_key(const nlohmann::json& obj, std::initializer_list<const char*> known) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; })) return it.key();
  return std::nullopt;
}

}  // namespace polymtsp
