#include "hsm/core/json.h"

#include "hsm/core/chunk_stream.h"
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
  const double v = j["version"].get<double>();  // any integer, however large, compares
  HSM_CHECK(v >= 1 && v <= max_version, DataError, path, ": version ", j["version"].dump(),
            " is not supported (this hsm reads up to ", max_version, ")");
  return static_cast<int>(v);
}

void WriteJsonFile(const std::string& path, const Json& j, bool pretty) {
  // Streamed: the text goes to the file as it is made (the bytes j.dump(1) or j.dump() gives),
  // so a large document (maps of 100,000 places) never exists twice in memory.
  AtomicFileWriter w(path);
  ChunkStream os([&](std::string_view piece) { w.Write(piece); });
  if (pretty) os.width(1);
  os << j << '\n';
  os.Drain();
  w.Close();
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

bool IsValidUtf8(std::string_view s, size_t* bad) {
  size_t i = 0;
  const size_t n = s.size();
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int len = 0;
    unsigned min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      min = 0x10000;
    }
    bool ok = len > 0 && i + len <= n;
    unsigned cp = ok ? c & (0xFF >> (len + 1)) : 0;
    for (int k = 1; ok && k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      ok = (d & 0xC0) == 0x80;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points beyond U+10FFFF are not UTF-8 either.
    ok = ok && cp >= min && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!ok) {
      if (bad) *bad = i;
      return false;
    }
    i += len;
  }
  return true;
}

}  // namespace hsm
