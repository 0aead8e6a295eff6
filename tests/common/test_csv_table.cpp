#include "common/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.hpp"
#include <nlohmann/json.hpp>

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

// Column names go into JSON reports: a header is accepted exactly when nlohmann's writer (an
// independent UTF-8 validator) can write it. Every 1- and 2-byte sequence and every 3- and 4-byte
// sequence whose later bytes vary over the continuation range and beyond: overlong forms,
// surrogates and code points above U+10FFFF must be refused (fuzz_csv found E0 9F 97 accepted).
TEST(CsvTable, HeaderNamesAreValidUtf8ExactlyWhenJsonCanWriteThem) {
  auto json_writes = [](const std::string& s) {
    try {
      (void)nlohmann::json(s).dump();
      return true;
    } catch (const nlohmann::json::exception&) {
      return false;
    }
  };
  auto csv_reads = [](const std::string& s) {
    try {
      (void)CsvTable::parse("x" + s + ",y\n1,2\n", "utf8.csv");
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  std::size_t tried = 0, refused = 0;
  auto check = [&](const std::string& s) {
    ++tried;
    const bool expected = json_writes(s);
    if (!expected) ++refused;
    ASSERT_EQ(csv_reads(s), expected) << "bytes " << ::testing::PrintToString(s);
  };
  // Bytes the CSV grammar itself gives a meaning (separators, line ends, quotes) are not names.
  auto plain = [](int b) { return b != ',' && b != '\n' && b != '\r' && b != '"' && b != ' ' && b != '\t' && b != '#' && b != 0; };
  for (int a = 0; a < 256; ++a) {
    if (!plain(a)) continue;
    check(std::string(1, static_cast<char>(a)));
    for (int b = 0; b < 256; ++b)
      if (plain(b)) check(std::string{static_cast<char>(a), static_cast<char>(b)});
  }
  for (int a = 0xe0; a <= 0xff; ++a)
    for (int b = 0x70; b <= 0xcf; ++b)
      for (int c : {0x41, 0x7f, 0x80, 0x9f, 0xa0, 0xbf, 0xc0}) {
        check(std::string{static_cast<char>(a), static_cast<char>(b), static_cast<char>(c)});
        check(std::string{static_cast<char>(a), static_cast<char>(b), static_cast<char>(c), static_cast<char>(0x80)});
      }
  std::printf("    %zu byte sequences, %zu refused\n", tried, refused);
  EXPECT_GT(refused, tried / 4);
}

// Issue 17: a spreadsheet's export (a byte-order mark, quoted header names) used to give
// "no column 'N' (did you mean '"N"'?)": CSV is read by an RFC 4180 parser (libcsv).
TEST(CsvTable, ReadsQuotedHeadersAfterAByteOrderMark) {
  CsvTable t = CsvTable::parse("\xEF\xBB\xBF\"N\",\"sigma_b\"\r\n\"100\",2.5\r\n200,\"3.5\"\r\n", "excel.csv");
  ASSERT_EQ(t.columns(), (std::vector<std::string>{"N", "sigma_b"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("N")[0], 100.0);
  EXPECT_EQ(t.column("sigma_b")[1], 3.5);
}

TEST(CsvTable, QuotedFieldsMayHoldCommasQuotesAndLineBreaks) {
  CsvTable t = CsvTable::parse("\"a, b\",\"say \"\"x\"\"\",\"two\nlines\"\n1,2,3\n# a comment between rows\n4,5,6\n", "f.csv");
  ASSERT_EQ(t.columns(), (std::vector<std::string>{"a, b", "say \"x\"", "two\nlines"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(1, 2), 6.0);
}

TEST(CsvTable, MalformedQuotingIsAnErrorWithItsLine) {
  for (const char* text : {"x,y\n1,2\n3,\"4\"5\n", "x,y\n1,\"2\n"}) {
    try {
      CsvTable::parse(text, "f.csv");
      FAIL() << text;
    } catch (const InputError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("f.csv:"), std::string::npos) << m;
      EXPECT_NE(m.find("RFC 4180"), std::string::npos) << m;
    }
  }
}

// What the reader accepts the writer gives back: names with separators, quotes, line breaks,
// spaces at the ends, a leading '#' (a comment at the start of a line) or a leading byte-order
// mark (found by fuzz_csv: a BOM after a comment line is part of the first name, and written
// first in a file it was stripped).
TEST(CsvTable, EveryNameTheReaderTakesIsWrittenBackTheSame) {
  CsvTable t({"\xEF\xBB\xBFl.w", "a,b", "say \"x\"", "two\nlines", " padded ", "#hash", std::string("nul\0in", 6), "plain"});
  t.add_row({1, 2, 3, 4, 5, 6, 7, 8});
  const CsvTable back = CsvTable::parse(t.to_string(), "t.csv");
  EXPECT_EQ(back.columns(), t.columns());
  ASSERT_EQ(back.rows(), 1u);
  EXPECT_EQ(back.at(0, 7), 8.0);
  const std::string text = "# a comment\n\xEF\xBB\xBFl.w,t\n2,35.1\n";
  const CsvTable odd = CsvTable::parse(text, "odd.csv");
  EXPECT_EQ(CsvTable::parse(odd.to_string(), "again.csv").columns(), odd.columns());
}
