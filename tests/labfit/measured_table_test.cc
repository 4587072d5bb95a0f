#include "labfit/measured_table.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "reports/paper_tables.h"

namespace photomodel {
namespace {

std::string TableError(const std::string& csv) {
  try {
    ParseFitnessTableCsv(csv, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeasuredTable, ReadsCsvInAnyColumnOrder) {
  const MeasuredTable t = ParseFitnessTableCsv(
      "# measured in our lab\nlux,cloth,fitness,light_source\n100,No.1,1.005,fluorescent\n\n"
      "1300, No.2 ,0.59,LED\n",
      "t.csv");
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.cells[1].cloth, "No.2");
  EXPECT_EQ(t.cells[1].light_source, "LED");
  EXPECT_DOUBLE_EQ(t.cells[1].lux, 1300);
  EXPECT_DOUBLE_EQ(t.cells[1].value, 0.59);
  EXPECT_EQ(t.source, "t.csv");
}

TEST(MeasuredTable, BadCsvNamesFileLineAndColumn) {
  const std::string header = "cloth,light_source,lux,fitness\n";
  EXPECT_NE(TableError(header + "No.1,led,abc,0.5\n").find("t.csv:2:3"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,abc,0.5\n").find("lux"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,100,x\n").find("t.csv:2:4"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,-5,0.5\n").find("t.csv:2:3"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,100,nan\n").find("t.csv:2:4"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,100\n").find("t.csv:2: expected 4 fields"), std::string::npos);
  EXPECT_NE(TableError(header + "No.1,led,100,0.5\nNo.1,led,100,0.6\n").find("t.csv:3"), std::string::npos);
  EXPECT_NE(TableError(header + ",led,100,0.5\n").find("t.csv:2:1"), std::string::npos);
  EXPECT_NE(TableError("cloth,light,lux,fitness\n").find("t.csv:1:2: unknown column \"light\""), std::string::npos);
  EXPECT_NE(TableError("cloth,lux,fitness\n").find("no column \"light_source\""), std::string::npos);
  EXPECT_NE(TableError("").find("empty table"), std::string::npos);
  EXPECT_NE(TableError(header).find("no cells"), std::string::npos);
  EXPECT_THROW(ReadFitnessTableCsv("/nonexistent/table.csv"), InputError);
}

TEST(MeasuredTable, PaperTablesHave120Cells) {
  const MeasuredTable t = ReadPaperFitnessTable(PaperTablesPath());
  EXPECT_EQ(t.cells.size(), 120u);
  const auto v = GridLookup(t.cells, "led", "No.12", 400);
  ASSERT_TRUE(v);
  EXPECT_DOUBLE_EQ(*v, 0.3956);
}

}  // namespace
}  // namespace photomodel
