// The tolerant delimited-text reader on the dialects lab software writes, and its error messages.
#include <gtest/gtest.h>

#include "ballast/data/error.h"
#include "ballast/data/text_table.h"

namespace ballast::data {
namespace {

// Expected error text: "<file>:<line>[:<column>]: ..."
std::string error_of(std::string_view bytes, const std::string& name = "t.csv") {
  try {
    parse_text_table(bytes, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DataTextTable, SemicolonDecimalCommaGermanHeaders) {
  const TextTable t = parse_text_table("Zeit [s];Kraft [kN];Weg (mm)\n0,0;0,5;-0,010\n2,0;1.234,5;0,020\n", "a.csv");
  EXPECT_EQ(t.delimiter, ';');
  EXPECT_TRUE(t.decimal_comma);
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.columns[1].name, "Kraft");
  EXPECT_EQ(t.columns[1].unit, "kN");
  EXPECT_EQ(t.columns[2].unit, "mm");
  EXPECT_DOUBLE_EQ(t.columns[1].values[1], 1234.5);
  EXPECT_DOUBLE_EQ(t.columns[2].values[0], -0.01);
  EXPECT_EQ(t.header_line, 1u);
  EXPECT_EQ(t.row_lines, (std::vector<std::size_t>{2, 3}));
}

TEST(DataTextTable, CommaDecimalPointQuotedHeadersCrlf) {
  const TextTable t = parse_text_table("\"Time (s)\",\"Force, normal (kN)\"\r\n0,1.5\r\n2,2.5e1\r\n", "b.csv");
  EXPECT_EQ(t.delimiter, ',');
  EXPECT_FALSE(t.decimal_comma);
  EXPECT_EQ(t.columns[1].name, "Force, normal");
  EXPECT_DOUBLE_EQ(t.columns[1].values[1], 25.0);
}

TEST(DataTextTable, TabWithUnitRowAndMetadata) {
  const TextTable t = parse_text_table("# source: surrogate\n# seed: 7\nZeit\tWeg\n[s]\t[mm]\n0\t0,1\n2\t0,2\n", "c.txt");
  EXPECT_EQ(t.delimiter, '\t');
  EXPECT_EQ(t.unit_line, 4u);
  EXPECT_EQ(t.columns[1].unit, "mm");
  EXPECT_EQ(t.metadata.at("source"), "surrogate");
  EXPECT_EQ(t.metadata.at("seed"), "7");
}

TEST(DataTextTable, WhitespaceWithoutHeader) {
  const TextTable t = parse_text_table("  0.0   1.5  3\n  2.0   2.5  4\n", "d.dat");
  EXPECT_EQ(t.delimiter, ' ');
  EXPECT_EQ(t.header_line, 0u);
  EXPECT_EQ(t.columns[2].header, "column 3");
  EXPECT_DOUBLE_EQ(t.columns[2].values[1], 4.0);
}

TEST(DataTextTable, WhitespaceWithDecimalComma) {
  const TextTable t = parse_text_table("0,0 1,5\n2,0 2,5\n", "e.dat");
  EXPECT_EQ(t.delimiter, ' ');
  EXPECT_TRUE(t.decimal_comma);
  EXPECT_DOUBLE_EQ(t.columns[1].values[1], 2.5);
}

TEST(DataTextTable, EncodingsAreDecodedToUtf8) {
  // "Länge [mm]" in Latin-1, in UTF-8 with a BOM and in UTF-16LE with a BOM.
  const std::string latin1 = "L\xE4nge [mm];t [s]\n1;2\n3;4\n";
  const TextTable a = parse_text_table(latin1, "latin1.csv");
  EXPECT_EQ(a.encoding, "latin-1");
  EXPECT_EQ(a.columns[0].name, "L\xC3\xA4nge");
  const TextTable b = parse_text_table("\xEF\xBB\xBFL\xC3\xA4nge [mm];t [s]\n1;2\n3;4\n", "bom.csv");
  EXPECT_EQ(b.encoding, "utf-8-bom");
  EXPECT_EQ(b.columns[0].name, "L\xC3\xA4nge");
  std::string utf16 = "\xFF\xFE";
  for (unsigned char c : std::string("L\xE4nge [mm];t [s]\n1;2\n3;4\n")) utf16 += char(c), utf16 += '\0';
  const TextTable c = parse_text_table(utf16, "utf16.csv");
  EXPECT_EQ(c.encoding, "utf-16le");
  EXPECT_EQ(c.columns[0].name, "L\xC3\xA4nge");
  EXPECT_NE(c.find("Laenge"), nullptr) << "umlauts fold for matching";
}

TEST(DataTextTable, PreambleTextIsSkippedAndKept) {
  const TextTable t = parse_text_table("Versuch: Scherversuch 10 kN\nOperator: X\n\nZeit [s];F [kN]\n0;1\n2;3\n", "p.csv");
  EXPECT_EQ(t.header_line, 4u);
  EXPECT_EQ(t.metadata.at("versuch"), "Scherversuch 10 kN");
}

TEST(DataTextTable, HeaderMatchingIgnoresCaseSpacingAndUnits) {
  const TextTable t = parse_text_table("Weg_Aufnehmer  1 [mm];Zeit [s]\n1;2\n3;4\n", "h.csv");
  EXPECT_NE(t.find("weg aufnehmer 1"), nullptr);
  EXPECT_NE(t.find("Weg_Aufnehmer 1 [mm]"), nullptr);
  EXPECT_EQ(t.find("Weg"), nullptr);
}

TEST(DataTextTable, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of(""), "t.csv:1: empty file");
  EXPECT_EQ(error_of("\n\n# only a comment\n"), "t.csv:1: no table, only comments");
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN]\n0;1\n2;abc\n"), "t.csv:3:2: 'abc' in column 'Kraft [kN]' is not a number");
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN]\n0;1\nNaN;2\n"), "t.csv:3:1: 'NaN' in column 'Zeit [s]' is not a finite number");
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN]\n0;1\n2;inf\n"), "t.csv:3:2: 'inf' in column 'Kraft [kN]' is not a finite number");
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN];Weg [mm]\n0;1;2\n2;3\n4;5;6\n"),
            "t.csv:3:3: expected 3 fields like the header on line 1, found 2");
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN]\n0;1,5\n2;1.5\n"), "t.csv:3:2: '1.5' in column 'Kraft [kN]' is not a number (this file uses a decimal comma)")
      << "a decimal point is ambiguous in a decimal-comma file";
  EXPECT_EQ(error_of("Zeit [s];Kraft [kN]\nZeit;Kraft\n"), "t.csv:2: no data rows: no line with 2 mostly numeric fields");
}

}  // namespace
}  // namespace ballast::data
