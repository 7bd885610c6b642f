#pragma once
// Line-by-line reading of a text file's content and its tokens, shared by the readers of io/.
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace hsm::io {

// Calls fn(line_number, line) for every line of `text` (1-based, without the '\n'). A final
// '\n' does not start another line.
template <typename Fn>
void ForEachLine(std::string_view text, Fn&& fn) {
  long line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    fn(++line, text.substr(pos, end - pos));
    pos = end + 1;
  }
}

// Splits a line on spaces and tabs (a trailing '\r' is whitespace) into *out.
inline void SplitTokens(std::string_view line, std::vector<std::string_view>* out) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  out->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const size_t b = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > b) out->push_back(line.substr(b, i - b));
  }
}

// A whole token as an integer (one leading '+' allowed). false: not an integer of Int's range.
template <typename Int>
bool ParseInt(std::string_view s, Int* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// A whole token as a double. false: not a number. A number too large gives +-inf (so the caller
// reports it as non-finite), "nan" / "inf" parse as such.
inline bool ParseDouble(std::string_view s, double* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const char* e = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), e, *out);
  if (ptr != e) return false;
  if (ec == std::errc::result_out_of_range) {
    *out = std::strtod(std::string(s).c_str(), nullptr);  // +-inf, or a denormal / 0
    return true;
  }
  return ec == std::errc();
}

}  // namespace hsm::io
