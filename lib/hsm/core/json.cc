#include "hsm/core/json.h"

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/version.h"

namespace hsm {

Json JsonHeader(const std::string& kind, int version) {
  return Json{{"format", "hsm." + kind}, {"version", version}, {"hsm_version", VersionString()}};
}

Json ReadJsonFile(const std::string& path) {
  const std::string text = ReadTextFile(path);
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // a syntax error, or a number out of range
    throw DataError(path + ": not valid JSON: " + e.what());
  }
}

int CheckJsonFormat(const Json& j, const std::string& kind, int max_version,
                    const std::string& path) {
  HSM_CHECK(j.is_object() && j.contains("format") && j["format"].is_string(), DataError, path,
            ": no \"format\" key (expected \"hsm.", kind, "\")");
  const std::string f = j["format"].get<std::string>();
  HSM_CHECK(f == "hsm." + kind, DataError, path, ": format is \"", f, "\", expected \"hsm.", kind,
            "\"");
  HSM_CHECK(j.contains("version") && j["version"].is_number_integer(), DataError, path,
            ": no integer \"version\" key");
  const int v = j["version"].get<int>();
  HSM_CHECK(v >= 1 && v <= max_version, DataError, path, ": version ", v,
            " is not supported (this hsm reads up to ", max_version, ")");
  return v;
}

void WriteJsonFile(const std::string& path, const Json& j, bool pretty) {
  std::string s = pretty ? j.dump(1) : j.dump();
  s += '\n';
  AtomicWriteFile(path, s);
}

Json ParseJsonLine(std::string_view line, const std::string& where) {
  try {
    return Json::parse(line);
  } catch (const Json::exception& e) {
    std::string msg = e.what();
    if (const size_t c = msg.find(", column "); c != std::string::npos) {
      msg = msg.substr(c + 2);
    } else if (const size_t b = msg.find("] "); b != std::string::npos) {
      msg = msg.substr(b + 2);
    }
    throw DataError(where + "not valid JSON: " + msg);
  }
}

}  // namespace hsm
