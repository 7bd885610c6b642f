#pragma once
// JSON helpers: every hsm output carries "format": "hsm.<kind>" and "version" keys, and every
// reader checks them.
#include <cmath>
#include <concepts>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

// Reading an integer from JSON (j.get<int>() and the like) checks the number: nlohmann converts
// a floating-point number to an integer type with a cast, undefined behaviour when it is out of
// the type's range (1e46 as an int), and a file may hold anything. A number that is not whole or
// does not fit is a type_error (302), as a string in its place would be; writing is unchanged.
// Every hsm file includes nlohmann through this header, so every get<> sees this serializer.
namespace nlohmann {
template <typename T>
requires(std::integral<T> && !std::same_as<T, bool>) struct adl_serializer<T, void> {
  template <typename BasicJson>
  static void to_json(BasicJson& j, T v) {
    ::nlohmann::to_json(j, v);
  }
  template <typename BasicJson>
  static void from_json(const BasicJson& j, T& v) {
    if (j.is_number_integer() || j.is_number_unsigned()) {
      const bool fits =
          j.is_number_unsigned()
              ? j.template get_ref<const typename BasicJson::number_unsigned_t&>() <=
                    static_cast<std::make_unsigned_t<std::intmax_t>>(std::numeric_limits<T>::max())
              : std::in_range<T>(j.template get_ref<const typename BasicJson::number_integer_t&>());
      if (fits) {
        ::nlohmann::from_json(j, v);
        return;
      }
    } else if (j.is_number_float()) {
      const double d = j.template get_ref<const typename BasicJson::number_float_t&>();
      // The range check in double: both bounds are exact powers of two (or zero) in double.
      if (std::isfinite(d) && d == std::floor(d) &&
          d >= static_cast<double>(std::numeric_limits<T>::min()) &&
          d < 2.0 * static_cast<double>(std::numeric_limits<T>::max() / 2 + 1)) {
        v = static_cast<T>(d);
        return;
      }
    } else {
      ::nlohmann::from_json(j, v);  // nlohmann's own type error
      return;
    }
    throw typename BasicJson::type_error(BasicJson::type_error::create(
        302, "number " + j.dump() + " is not a whole number in the range of the integer read", &j));
  }
};
}  // namespace nlohmann

namespace hsm {

using Json = nlohmann::json;

// {"format": "hsm.<kind>", "version": version, "hsm_version": git describe}.
Json JsonHeader(const std::string& kind, int version);
// Parses a JSON file; throws IoError / DataError naming the path.
Json ReadJsonFile(const std::string& path);
// Parses one line of a JSON Lines file; a syntax error is a DataError "<where>not valid JSON:
// <column and reason>" (nlohmann's own line count, always 1 here, is dropped). `where` is the
// "file:line: " prefix.
Json ParseJsonLine(std::string_view line, const std::string& where);
// Checks "format" == "hsm.<kind>" and 1 <= version <= max_version; returns the version.
int CheckJsonFormat(const Json& j, const std::string& kind, int max_version,
                    const std::string& path);
// Whether s is valid UTF-8 (what JSON strings must be: a name read from a text file ends up in
// JSON outputs, which cannot hold other bytes). On false, *bad (when given) is the offset of
// the first byte that is not.
bool IsValidUtf8(std::string_view s, size_t* bad = nullptr);
// Pretty (indent 1) or compact dump, then AtomicWriteFile.
void WriteJsonFile(const std::string& path, const Json& j, bool pretty = true);

}  // namespace hsm
