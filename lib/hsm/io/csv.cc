#include "hsm/io/csv.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::io {
namespace {

std::string Trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
  throw DataError(path + ": no column '" + name + "' (columns: " + have + ")");
}

double CsvTable::Number(size_t r, int c) const {
  const std::string& s = rows[r][static_cast<size_t>(c)];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  HSM_CHECK(!s.empty() && end && *end == '\0' && std::isfinite(v), DataError, path, ":", lines[r],
            ": column '", header[static_cast<size_t>(c)], "': '", s, "' is not a finite number");
  return v;
}

CsvTable ReadCsv(const std::string& path) {
  const std::string text = ReadTextFile(path);
  CsvTable t;
  t.path = path;
  size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  long line_no = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (Trim(line).empty()) continue;
    std::vector<std::string> fields = SplitFields(line);
    if (t.header.empty()) {
      std::set<std::string> seen;
      for (const auto& h : fields) {
        HSM_CHECK(!h.empty(), DataError, path, ":", line_no, ": empty column name in the header");
        HSM_CHECK(seen.insert(h).second, DataError, path, ":", line_no, ": column '", h,
                  "' appears twice in the header");
      }
      t.header = std::move(fields);
      continue;
    }
    HSM_CHECK(fields.size() == t.header.size(), DataError, path, ":", line_no, ": ", fields.size(),
              " fields, the header has ", t.header.size());
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line_no);
  }
  HSM_CHECK(!t.header.empty(), DataError, path, ": empty file (expected a CSV header row)");
  return t;
}

void WriteCsv(const std::string& path, std::span<const std::string> header,
              const std::vector<std::vector<std::string>>& rows) {
  CsvWriter w(path, header);
  for (const auto& r : rows) w.Row(r);
  w.Close();
}

CsvWriter::CsvWriter(const std::string& path, std::span<const std::string> header)
    : out_(path), width_(header.size()), rows_(-1) {  // row 0: the header
  Row(header);
}

void CsvWriter::Field(std::string_view field) {
  bool bad = false;  // no early exit: the loop vectorises
  for (const char c : field) bad |= (c == ',') | (c == '\n') | (c == '\r');
  HSM_CHECK(!bad, DataError, out_.path(), ": row ", rows_ + 1, ": field '", field,
            "' contains a comma or a line break");
  HSM_CHECK(fields_ < width_, DataError, out_.path(), ": row ", rows_ + 1, " has more than ",
            width_, " fields");
  if (fields_++) row_ += ',';
  row_ += field;
}

void CsvWriter::EndRow() {
  HSM_CHECK(fields_ == width_, DataError, out_.path(), ": row ", rows_ + 1, " has ", fields_,
            " fields for ", width_, " columns");
  row_ += '\n';
  out_.Write(row_);
  row_.clear();
  fields_ = 0;
  ++rows_;
}

void CsvWriter::Row(std::span<const std::string> fields) {
  for (const std::string& f : fields) Field(f);
  EndRow();
}

void CsvWriter::Close() { out_.Close(); }

}  // namespace hsm::io
