#include "calibrate/csv.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "temp_file.h"

namespace granlab::calibrate {
namespace {

using testing::input_error_of;
using testing::TempFile;

const std::vector<CsvColumn> kColumns = {
    {"x", true, 0.0, true, {}, false},
    {"y", true, {}, false, {}, false},
    {"w", false, 0.0, false, 1.0, true},
};

TEST(Csv, ReadsColumnsByNameSkipsCommentsKeepsIgnored) {
  TempFile f("# a comment\n\ny, extra ,x\n1.5,foo,2\n-3,bar,4e-3\n");
  const CsvTable t = read_csv(f.path(), kColumns);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.line[0], 4);
  EXPECT_EQ(t.line[1], 5);
  EXPECT_DOUBLE_EQ(*t.values[0][0], 2.0);
  EXPECT_DOUBLE_EQ(*t.values[1][1], -3.0);
  EXPECT_DOUBLE_EQ(*t.values[0][1], 4e-3);
  EXPECT_FALSE(t.present[2]);
  EXPECT_FALSE(t.values[2][0].has_value());
  ASSERT_EQ(t.ignored_columns.size(), 1u);
  EXPECT_EQ(t.ignored_columns[0], "extra");
}

TEST(Csv, EmptyOptionalCellIsAbsentEmptyRequiredCellIsAnError) {
  TempFile ok("x,y,w\n1,2,\n1,2,0.5\n");
  const CsvTable t = read_csv(ok.path(), kColumns);
  EXPECT_FALSE(t.values[2][0].has_value());
  EXPECT_DOUBLE_EQ(*t.values[2][1], 0.5);
  TempFile bad("x,y,w\n1,,0.5\n");
  const std::string m = input_error_of([&] { read_csv(bad.path(), kColumns); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("'y'"), std::string::npos) << m;
}

TEST(Csv, ErrorsNameFileLineColumnValueAndRange) {
  TempFile missing("x,w\n1,0.5\n");
  std::string m = input_error_of([&] { read_csv(missing.path(), kColumns); });
  EXPECT_NE(m.find(missing.path() + ":1:"), std::string::npos) << m;
  EXPECT_NE(m.find("'y'"), std::string::npos) << m;

  TempFile nan("x,y\n1,2\n1,abc\n");
  m = input_error_of([&] { read_csv(nan.path(), kColumns); });
  EXPECT_NE(m.find(":3:"), std::string::npos) << m;
  EXPECT_NE(m.find("'abc'"), std::string::npos) << m;

  TempFile range("x,y,w\n1,2,1\n");
  m = input_error_of([&] { read_csv(range.path(), kColumns); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 1)"), std::string::npos) << m;

  TempFile neg("x,y\n0,2\n");
  m = input_error_of([&] { read_csv(neg.path(), kColumns); });
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;

  TempFile cells("x,y\n1,2,3\n");
  m = input_error_of([&] { read_csv(cells.path(), kColumns); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;

  TempFile header_only("x,y\n");
  m = input_error_of([&] { read_csv(header_only.path(), kColumns); });
  EXPECT_NE(m.find("data row"), std::string::npos) << m;

  m = input_error_of([&] { read_csv("/nonexistent/granlab.csv", kColumns); });
  EXPECT_NE(m.find("/nonexistent/granlab.csv"), std::string::npos) << m;

  TempFile inf("x,y\n1,inf\n");
  m = input_error_of([&] { read_csv(inf.path(), kColumns); });
  EXPECT_NE(m.find("finite"), std::string::npos) << m;
}

}  // namespace
}  // namespace granlab::calibrate
