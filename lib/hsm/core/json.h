#pragma once
// JSON helpers: every hsm output carries "format": "hsm.<kind>" and "version" keys, and every
// reader checks them.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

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
