// FORTRAN fixed-column fields of the seed report's cards: I5, F10.0 (implied point: none),
// E10.4 (implied point 4 digits from the right), exponents E/D/sign-only, blanks.
#include <gtest/gtest.h>

#include "whirl/io/deck/CardFields.hpp"
#include "whirl/core/Error.hpp"

using namespace whirl;
using namespace whirl::deck;

namespace {

const CardPlace kAt{"t.deck", 7, "Card 4 (shaft segment 3 of LSEG = 32)"};
const FieldSpec kI = integerField(0, "L", "segment index");
const FieldSpec kF = realField(11, 10, 0, "X", "length [in]");
const FieldSpec kE = realField(11, 10, 4, "DO", "weight density");

std::string at11(const std::string& field) { return std::string(10, ' ') + field; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CardFields, IntegerI5) {
  EXPECT_EQ(readInteger("   32", kI, kAt), 32);
  EXPECT_EQ(readInteger("   -1", kI, kAt), -1);
  EXPECT_EQ(readInteger("     ", kI, kAt), 0);  // blank field = 0
  EXPECT_EQ(readInteger("", kI, kAt), 0);       // short line: blank
  EXPECT_EQ(readInteger("   +7xyz", kI, kAt), 7);  // only columns 1-5 belong to the field
}

TEST(CardFields, IntegerErrorsNameCardLineColumns) {
  const std::string e = errorOf([] { readInteger("32   ", kI, kAt); });
  EXPECT_NE(e.find("t.deck:7: Card 4 (shaft segment 3 of LSEG = 32), columns 1-5 (L, segment index)"), std::string::npos) << e;
  EXPECT_NE(e.find("not right-justified"), std::string::npos) << e;
  EXPECT_NE(e.find("would be 32000"), std::string::npos) << e;  // FORTRAN IV blank = zero
  EXPECT_NE(errorOf([] { readInteger(" 1 2 ", kI, kAt); }).find("blanks between its digits"), std::string::npos);
  EXPECT_NE(errorOf([] { readInteger("  1.0", kI, kAt); }).find("is not an integer"), std::string::npos);
  EXPECT_NE(errorOf([] { readInteger("  \t 1", kI, kAt); }).find("tab"), std::string::npos);
}

TEST(CardFields, RealF10WithAndWithoutPoint) {
  EXPECT_DOUBLE_EQ(readReal(at11("  160000.0"), kF, kAt), 160000.0);
  EXPECT_DOUBLE_EQ(readReal(at11("    160000"), kF, kAt), 160000.0);  // F10.0: no implied decimals
  EXPECT_DOUBLE_EQ(readReal(at11("1.5       "), kF, kAt), 1.5);        // trailing blanks after a point: zeros
  EXPECT_DOUBLE_EQ(readReal(at11("      .496"), kF, kAt), 0.496);
  EXPECT_DOUBLE_EQ(readReal(at11("   -2.5E-1"), kF, kAt), -0.25);
  EXPECT_DOUBLE_EQ(readReal(at11("   1.5D+03"), kF, kAt), 1500.0);     // D exponent
  EXPECT_DOUBLE_EQ(readReal(at11("    1.5+03"), kF, kAt), 1500.0);     // sign-only exponent
  EXPECT_DOUBLE_EQ(readReal(at11("          "), kF, kAt), 0.0);
  EXPECT_EQ(readReal(at11("1.79327262"), kF, kAt), 1.79327262);        // exact decimal conversion
}

TEST(CardFields, RealE10ImpliedDecimals) {
  EXPECT_DOUBLE_EQ(readReal(at11("     12345"), kE, kAt), 1.2345);     // E10.4 without a point
  EXPECT_DOUBLE_EQ(readReal(at11("   12345E2"), kE, kAt), 123.45);
  EXPECT_DOUBLE_EQ(readReal(at11("1.5282E+05"), kE, kAt), 152820.0);
  EXPECT_DOUBLE_EQ(readReal(at11(".52820D+06"), kE, kAt), 528200.0);
  EXPECT_DOUBLE_EQ(readReal(at11("     0.283"), kE, kAt), 0.283);      // a point overrides the implied one
}

TEST(CardFields, RealErrors) {
  const std::string e = errorOf([] { readReal(at11("15        "), kF, kAt); });
  EXPECT_NE(e.find("columns 11-20 (X, length [in])"), std::string::npos) << e;
  EXPECT_NE(e.find("not right-justified"), std::string::npos) << e;
  EXPECT_NE(e.find("F10.0"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { readReal(at11("1.0E+5    "), kF, kAt); }).find("exponent"), std::string::npos);
  EXPECT_NE(errorOf([] { readReal(at11("  1. 5    "), kF, kAt); }).find("blanks inside"), std::string::npos);
  EXPECT_NE(errorOf([] { readReal(at11("  3.1.4   "), kF, kAt); }).find("not a number"), std::string::npos);
  EXPECT_NE(errorOf([] { readReal(at11("    1.5E  "), kF, kAt); }).find("exponent"), std::string::npos);
  EXPECT_NE(errorOf([] { readReal(at11("      E+05"), kF, kAt); }).find("no digits"), std::string::npos);
}

TEST(CardFields, FormatReadsBack) {
  // exact where the value has a 10-column form, else the closest (9 significant digits)
  for (double v : {160000.0, 0.283, 3e7, 1.15e7, 0.496, 1e-5, -2.5, 669560.0, 924.12, 0.0, 6.0114e1, 1.2345e-12}) {
    for (const FieldSpec& f : {kF, kE}) {
      const std::string s = formatReal(v, f, "test");
      ASSERT_EQ(s.size(), 10u) << s;
      EXPECT_EQ(readReal(at11(s), f, kAt), v) << s << " (" << f.format() << ")";
    }
  }
  const double calibrated = 1.7932726172964923;
  const std::string s = formatReal(calibrated, kF, "test");
  EXPECT_EQ(s, "1.79327262");
  EXPECT_NEAR(readReal(at11(s), kF, kAt), calibrated, 1e-8 * calibrated);  // 10 columns: 9 digits
  EXPECT_EQ(formatReal(160000.0, kF, "t"), "  160000.0");
  EXPECT_EQ(formatInteger(-1, kI, "t"), "   -1");
  EXPECT_NE(errorOf([] { formatInteger(123456, kI, "Card 3 LSEG"); }).find("does not fit"), std::string::npos);
}
