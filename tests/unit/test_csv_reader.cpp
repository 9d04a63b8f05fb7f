// The one CSV reader (whirl/core/CsvReader.hpp): records, metadata, numbers, unit headers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "whirl/core/CsvReader.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;

namespace {

std::vector<CsvRecord> records(const std::string& text, const CsvFormat& format = {}) {
  CsvReader csv(text, "t.csv", format);
  std::vector<CsvRecord> out;
  CsvRecord r;
  while (csv.next(r)) out.push_back(r);
  return out;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CsvReader, SkipsCommentsAndBlankLinesAndKeepsLineNumbers) {
  const auto r = records("# comment\n\n  a, b ,c\r\n1,,2,\n   # indented comment\n3,4");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].line, 3);
  EXPECT_EQ(r[0].cells, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r[0].text, "  a, b ,c\r");  // as written, for messages
  EXPECT_EQ(r[1].line, 4);
  EXPECT_EQ(r[1].cells, (std::vector<std::string>{"1", "", "2", ""}));  // empty cells are kept
  EXPECT_EQ(r[2].line, 6);
  EXPECT_EQ(r[2].cells, (std::vector<std::string>{"3", "4"}));
}

TEST(CsvReader, MergedSeparatorsDropEmptyCells) {
  const CsvFormat blanks{", ;\t", true, false};
  const auto r = records("0.1  ;\t2,,3\n#! not metadata here\n", blanks);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].cells, (std::vector<std::string>{"0.1", "2", "3"}));
}

TEST(CsvReader, MetadataLinesAreKeptInFileOrder) {
  CsvReader csv("#! length_over_diameter = 0.5\nS\n1\n#!  note =  two words \n", "m.csv");
  CsvRecord r;
  EXPECT_TRUE(csv.next(r));
  EXPECT_EQ(csv.metadata().at("length_over_diameter"), "0.5");
  EXPECT_TRUE(csv.next(r));
  EXPECT_EQ(csv.where(r), "m.csv:3");
  EXPECT_FALSE(csv.next(r));
  EXPECT_EQ(csv.metadata().at("note"), "two words");
  // a malformed metadata line is reported where it is, after the records before it
  CsvReader bad("S\n1\n#! no equals sign\n", "bad.csv");
  EXPECT_TRUE(bad.next(r));
  EXPECT_TRUE(bad.next(r));
  EXPECT_EQ(message([&] { bad.next(r); }), "bad.csv:3: metadata line needs '#! key = value'");
}

TEST(CsvReader, QuotedCellsKeepSeparatorsQuotesAndBlanks) {
  CsvFormat f;
  f.quotes = true;
  const auto r = records("speed [rpm],whirl,note\n1.5,\"forward\",\"a, \"\"b\"\" \"\n 2 , \"\",x\n", f);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].cells, (std::vector<std::string>{"speed [rpm]", "whirl", "note"}));
  EXPECT_EQ(r[1].cells, (std::vector<std::string>{"1.5", "forward", "a, \"b\" "}));
  EXPECT_EQ(r[2].cells, (std::vector<std::string>{"2", "", "x"}));
  // without quotes the same line is split at every comma
  EXPECT_EQ(records("\"a, b\",c\n")[0].cells.size(), 3u);
  EXPECT_EQ(message([&] { records("1,\"open\n", f); }), "t.csv:1: a quoted cell is not closed");
}

TEST(CsvReader, NumbersAreWholeCellsWithoutOverflow) {
  EXPECT_EQ(CsvReader::number("1.5e3"), 1500.0);
  EXPECT_EQ(CsvReader::number("-2"), -2.0);
  EXPECT_FALSE(CsvReader::number(""));
  EXPECT_FALSE(CsvReader::number("1.5x"));
  EXPECT_FALSE(CsvReader::number("abc"));
  EXPECT_FALSE(CsvReader::number("1e999"));  // overflow
  ASSERT_TRUE(CsvReader::number("inf"));     // a number; finiteness is the caller's rule
  EXPECT_TRUE(std::isinf(*CsvReader::number("inf")));
}

TEST(CsvReader, MissingFileNamesTheFileAndWhatItIs) {
  EXPECT_EQ(message([] { CsvReader::open("/nonexistent/h.csv", "time-history file"); }),
            "/nonexistent/h.csv: cannot open time-history file: No such file or directory");
  EXPECT_EQ(message([] { CsvTable::read("/nonexistent/t.csv"); }),
            "/nonexistent/t.csv: cannot open table file: No such file or directory");
}

TEST(CsvTable, HeaderUnitsAndValues) {
  const CsvTable t = CsvTable::parse("#! source = test\nspeed [rpm], k [lbf/in], S\n1000, 1, 0.5\n2000, 2, 0.25\n", "u.csv");
  ASSERT_EQ(t.columns().size(), 3u);
  EXPECT_EQ(t.columns()[1].name, "k");
  EXPECT_EQ(t.columns()[1].unit, "lbf/in");
  EXPECT_EQ(t.columns()[2].unit, "");
  EXPECT_EQ(t.rowCount(), 2u);
  EXPECT_EQ(t.where(1), "u.csv:4");
  EXPECT_EQ(t.whereColumn(1), "u.csv: column 'k'");
  EXPECT_EQ(t.find("S"), 2);
  EXPECT_EQ(t.find("nope"), -1);
  EXPECT_EQ(t.metadata().at("source"), "test");
  EXPECT_DOUBLE_EQ(t.si(0, Quantity::Speed)[1], rpmToRadPerSec(2000.0));
  EXPECT_DOUBLE_EQ(t.si(1, Quantity::Stiffness)[0], Units(UnitSystem::US).toSI(Quantity::Stiffness, 1.0));
  EXPECT_EQ(t.si(2, Quantity::Dimensionless)[1], 0.25);
}

TEST(CsvTable, ErrorsNameFileLineColumnAndValue) {
  auto parse = [](const std::string& text) { return message([&] { CsvTable::parse(text, "e.csv"); }); };
  EXPECT_EQ(parse("a, b\n1, 2\n3, x\n"), "e.csv:3: column 'b' value 'x' is not a finite number");
  EXPECT_EQ(parse("a, b\n1, nan\n"), "e.csv:2: column 'b' value 'nan' is not a finite number");
  EXPECT_EQ(parse("a, b\n1, 2, 3\n"), "e.csv:2: 3 values, the header has 2 columns");
  EXPECT_EQ(parse("a, b\n1,\n"), "e.csv:2: column 'b' value '' is not a finite number");
  EXPECT_EQ(parse("a [m, b\n1, 2\n"), "e.csv:1: header cell 'a [m' is malformed; write 'name [unit]'");
  EXPECT_EQ(parse("a, a\n1, 2\n"), "e.csv:1: column 'a' appears twice");
  EXPECT_EQ(parse("a, [m]\n1, 2\n"), "e.csv:1: empty column name in the header");
  EXPECT_EQ(parse("# nothing\n"), "e.csv: the table has no header line");
  EXPECT_EQ(parse("a, b\n"), "e.csv: the table has no data rows");
  const CsvTable t = CsvTable::parse("f [kHz], d [m], s\n1, 2, 3\n", "e.csv");
  EXPECT_EQ(message([&] { t.si(0, Quantity::Frequency); }), "e.csv: column 'f': unit 'kHz' is not valid here; valid: Hz, rad/s");
  EXPECT_EQ(message([&] { t.si(1, Quantity::Dimensionless); }),
            "e.csv: column 'd': unit 'm' given for a dimensionless quantity; write [-]");
  EXPECT_EQ(message([&] { t.si(2, Quantity::Length); }),
            "e.csv: column 's': the unit is missing; write it in brackets, e.g. [m]; valid: m, in");
}
