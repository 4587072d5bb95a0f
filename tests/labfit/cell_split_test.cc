#include "labfit/cell_split.h"

#include <gtest/gtest.h>

#include "engine/error.h"
#include "labfit/measured_table.h"
#include "reports/paper_tables.h"

namespace photomodel {
namespace {

TEST(CellSplit, DefaultFitsThreeLuxLevelsOfBothLights) {
  const MeasuredTable t = ReadPaperFitnessTable(PaperTablesPath());
  const SplitCells s = SplitTable(t.cells, CellSplit{}, "paper");
  EXPECT_EQ(s.fit.size(), 72u);
  EXPECT_EQ(s.held_out.size(), 48u);
  for (const auto& c : s.held_out) EXPECT_TRUE(c.lux == 400 || c.lux == 1000) << c.lux;
  for (const auto& c : s.fit) EXPECT_TRUE(c.lux == 100 || c.lux == 700 || c.lux == 1300) << c.lux;
}

TEST(CellSplit, FluorescentFitPredictsLed) {
  const MeasuredTable t = ReadPaperFitnessTable(PaperTablesPath());
  CellSplit split;
  split.fit_lights = {"Fluorescent"};  // case-insensitive
  const SplitCells s = SplitTable(t.cells, split, "paper");
  EXPECT_EQ(s.fit.size(), 36u);
  EXPECT_EQ(s.held_out.size(), 84u);
  for (const auto& c : s.fit) EXPECT_EQ(c.light_source, "fluorescent");
}

TEST(CellSplit, EmptyPartsAndUnknownNamesAreRefused) {
  const MeasuredTable t = ReadPaperFitnessTable(PaperTablesPath());
  CellSplit all;
  all.fit_lux.clear();
  EXPECT_THROW(SplitTable(t.cells, all, "paper"), InputError);  // nothing held out
  CellSplit typo;
  typo.fit_lux = {100, 750};
  try {
    SplitTable(t.cells, typo, "paper");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("750"), std::string::npos) << e.what();
  }
  CellSplit cloth;
  cloth.fit_cloths = {"No.13"};
  EXPECT_THROW(SplitTable(t.cells, cloth, "paper"), InputError);
}

}  // namespace
}  // namespace photomodel
