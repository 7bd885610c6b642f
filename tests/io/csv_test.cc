#include "hsm/io/csv.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::io {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

TEST(Csv, ReadsHeaderRowsAndLines) {
  TempDir dir;
  const std::string p = dir.Write("a.csv", "\xEF\xBB\xBFname, value\r\n\nx,1.5\r\ny , -2e3\n");
  const CsvTable t = ReadCsv(p);
  EXPECT_EQ(t.header, (std::vector<std::string>{"name", "value"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][0], "y");
  EXPECT_EQ(t.lines, (std::vector<long>{3, 4}));
  EXPECT_EQ(t.Column("value"), 1);
  EXPECT_DOUBLE_EQ(t.Number(1, 1), -2000.0);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { t.Column("truth"); },
                                    {"a.csv: no column 'truth' (columns: name, value)"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { t.Number(0, 0); },
                                    {"a.csv:3: column 'name': 'x' is not a finite number"}));
}

TEST(Csv, BadFilesAreErrorsNamingTheLine) {
  TempDir dir;
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadCsv(dir.Write("e.csv", "\n\n")); }, {"e.csv: empty file"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadCsv(dir.Write("w.csv", "a,b\n1,2\n3\n")); },
                                    {"w.csv:3: 1 fields, the header has 2"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadCsv(dir.Write("d.csv", "a,a\n")); },
                                    {"column 'a' appears twice"}));
  const CsvTable t = ReadCsv(dir.Write("n.csv", "a\nnan\ninf\n"));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { t.Number(0, 0); }, {"n.csv:2:"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { t.Number(1, 0); }, {"n.csv:3:"}));
}

TEST(Csv, WriteRoundTripsAndRefusesCommas) {
  TempDir dir;
  const std::vector<std::string> header{"a", "b"};
  WriteCsv(dir.File("o.csv"), header, {{"1", "x"}, {"2", ""}});
  EXPECT_EQ(ReadTextFile(dir.File("o.csv")), "a,b\n1,x\n2,\n");
  EXPECT_EQ(ReadCsv(dir.File("o.csv")).rows[1][1], "");
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        WriteCsv(dir.File("p.csv"), header, {{"1,2", "x"}});
      },
      {"contains a comma"}));
  EXPECT_FALSE(FileExists(dir.File("p.csv")));
}

TEST(Csv, StreamedWriterPublishesOnCloseOnly) {
  TempDir dir;
  const std::vector<std::string> header{"a", "b"};
  AtomicWriteFile(dir.File("o.csv"), "old\n");
  {
    CsvWriter w(dir.File("o.csv"), header);
    w.Field("1");
    w.Field("x");
    w.EndRow();
    EXPECT_EQ(ReadTextFile(dir.File("o.csv")), "old\n");  // not yet published
    EXPECT_TRUE(ThrowsWith<DataError>([&] { w.Field("a\nb"); }, {"o.csv", "row 2", "line break"}));
  }  // destroyed without Close(): the old file stays, no temporary is left
  EXPECT_EQ(ReadTextFile(dir.File("o.csv")), "old\n");
  EXPECT_EQ(dir.List(), std::vector<std::string>{"o.csv"});
  CsvWriter w(dir.File("o.csv"), header);
  // Many rows: written through the buffer, the same bytes as WriteCsv.
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < 100000; ++i) rows.push_back({std::to_string(i), std::to_string(-i)});
  for (const auto& r : rows) w.Row(r);
  EXPECT_EQ(w.rows(), 100000);
  w.Field("only one");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { w.EndRow(); }, {"1 fields for 2 columns"}));
  CsvWriter x(dir.File("x.csv"), header);
  x.Field("1");
  x.Field("2");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { x.Field("3"); }, {"more than 2 fields"}));
  CsvWriter y(dir.File("y.csv"), header);
  for (const auto& r : rows) y.Row(r);
  y.Close();
  WriteCsv(dir.File("z.csv"), header, rows);
  EXPECT_EQ(ReadTextFile(dir.File("y.csv")), ReadTextFile(dir.File("z.csv")));
  EXPECT_EQ(ReadCsv(dir.File("y.csv")).rows.size(), 100000u);
}

}  // namespace
}  // namespace hsm::io
