#include "common/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.hpp"

using hscell::CsvTable;
using hscell::InputError;

TEST(CsvTable, RoundTripsDoublesExactly) {
  CsvTable t({"a", "b"});
  t.add_row({0.1, 1.0 / 3.0});
  t.add_row({-1e-300, 6.02214076e23});
  CsvTable u = CsvTable::parse(t.to_string(), "mem");
  ASSERT_EQ(u.rows(), 2u);
  EXPECT_EQ(u.at(0, 1), 1.0 / 3.0);
  EXPECT_EQ(u.at(1, 0), -1e-300);
  EXPECT_EQ(u.column("b")[1], 6.02214076e23);
}

TEST(CsvTable, UnknownColumnNamesItAndSuggests) {
  CsvTable t = CsvTable::parse("sigma_b,N\n1,2\n", "f.csv");
  try {
    t.column("sigma_v");
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("'sigma_v'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'sigma_b'"), std::string::npos) << m;
  }
}

TEST(CsvTable, RejectsBadCellsWithLineAndColumn) {
  try {
    CsvTable::parse("x,y\n1,2\n3,abc\n", "f.csv");
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("f.csv:3"), std::string::npos) << m;
    EXPECT_NE(m.find("'y'"), std::string::npos) << m;
  }
  EXPECT_THROW(CsvTable::parse("x,y\n1\n", "f"), InputError);
  EXPECT_THROW(CsvTable::parse("", "f"), InputError);
  EXPECT_THROW(CsvTable::parse("x,y\n1,1e999\n", "f"), InputError);
}

TEST(CsvTable, ReadsNanAndSkipsCommentsAndBlankLines) {
  CsvTable t = CsvTable::parse("# c\nx\n\nnan\n2\n", "f");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_TRUE(std::isnan(t.at(0, 0)));
}
