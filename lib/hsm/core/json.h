#pragma once
// JSON helpers: every hsm output carries "format": "hsm.<kind>" and "version" keys, and every
// reader checks them.
#include <nlohmann/json.hpp>
#include <string>

namespace hsm {

using Json = nlohmann::json;

// {"format": "hsm.<kind>", "version": version, "hsm_version": git describe}.
Json JsonHeader(const std::string& kind, int version);
// Parses a JSON file; throws IoError / DataError naming the path.
Json ReadJsonFile(const std::string& path);
// Checks "format" == "hsm.<kind>" and 1 <= version <= max_version; returns the version.
int CheckJsonFormat(const Json& j, const std::string& kind, int max_version,
                    const std::string& path);
// Pretty (indent 1) or compact dump, then AtomicWriteFile.
void WriteJsonFile(const std::string& path, const Json& j, bool pretty = true);

}  // namespace hsm
