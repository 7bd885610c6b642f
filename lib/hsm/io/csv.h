#pragma once
// A plain CSV table: one header row, then rows of the same width; fields separated by commas, no
// quoting (hsm's own tables never need it). A UTF-8 BOM, trailing '\r' and blank lines are
// tolerated; surrounding spaces of a field are trimmed. Errors name the file and line.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsm/core/file.h"

namespace hsm::io {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<long> lines;  // 1-based file line of each row

  // Index of column `name`; DataError naming the file and the columns it has when absent.
  int Column(const std::string& name) const;
  // The field of row r, column c, as a finite number; DataError naming file, line and column.
  double Number(size_t r, int c) const;
};

// DataError on an empty file, a duplicate or empty header name, or a row of the wrong width.
CsvTable ReadCsv(const std::string& path);

// Writes header and rows atomically (IoError on failure); a field containing a comma or a line
// break is a DataError (this format has no quoting).
void WriteCsv(const std::string& path, std::span<const std::string> header,
              const std::vector<std::vector<std::string>>& rows);

// The same, streamed: fields are written as they come (memory stays bounded however many rows),
// and Close() publishes the file atomically; destroyed without Close(), nothing is published.
// DataError for a field with a comma or a line break, or a row of the wrong width.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::span<const std::string> header);
  void Field(std::string_view field);
  void EndRow();
  void Row(std::span<const std::string> fields);
  void Close();
  long rows() const { return rows_; }

 private:
  AtomicFileWriter out_;
  std::string row_;  // the row being written
  size_t width_ = 0, fields_ = 0;
  long rows_ = 0;
};

}  // namespace hsm::io
