#pragma once
// Line-by-line reading of a text file's content, shared by the readers of io/.
#include <string_view>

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

}  // namespace hsm::io
