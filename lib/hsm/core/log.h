#pragma once
// Logging to stderr. Info messages are suppressed by --quiet; warnings and errors never are.
#include <string>

namespace hsm {

void SetQuiet(bool quiet);
bool IsQuiet();
void LogInfo(const std::string& msg);
void LogWarning(const std::string& msg);

}  // namespace hsm
