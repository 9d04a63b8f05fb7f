#pragma once
/// @file CardFields.hpp
/// Fixed-column FORTRAN fields of the seed report's input cards (AFAPL-TR-78-6 Part I,
/// Sec. 3.1): I5 integers, F10.0 and E10.4 reals. Reading follows FORTRAN formatted input:
/// an all-blank field is 0; a real without a decimal point has an implied one d digits from
/// the right (F10.0: none, E10.4: four); exponents may be written E+05, D+05 or +05.
/// Blanks inside a number are refused: the report's FORTRAN read them as zeros, so "1    "
/// in an I5 field meant 10000 there; Whirl names the field instead of guessing.
#include <string>
#include <vector>
#include "whirl/core/Export.hpp"

namespace whirl::deck {

enum class FieldKind { Integer, Real };

/// One field of a card: columns first..first+width-1 (1-based), its FORTRAN format.
struct WHIRL_API FieldSpec {
  int first = 1;
  int width = 5;
  FieldKind kind = FieldKind::Integer;
  int decimals = 0;          ///< d of Fw.d / Ew.d (implied decimal point)
  std::string name;          ///< the report's variable name, e.g. "LSEG"
  std::string meaning;       ///< e.g. "number of shaft segments"
  std::string format() const;  ///< "I5", "F10.0", "E10.4"
  int last() const { return first + width - 1; }
};

/// Where a card is: the file, its line and what it is ("Card 4 (shaft segment 3)").
struct CardPlace {
  std::string file;
  int line = 0;
  std::string card;
};

/// "FILE:LINE: CARD, columns A-B (NAME, meaning)" for messages about one field.
WHIRL_API std::string describe(const CardPlace& at, const FieldSpec& f);

/// The raw text of a field (blank-padded if the line is short).
WHIRL_API std::string fieldText(const std::string& line, const FieldSpec& f);

/// Parse a field. InputError naming card, line, columns, the text and the valid form.
WHIRL_API long readInteger(const std::string& line, const FieldSpec& f, const CardPlace& at);
WHIRL_API double readReal(const std::string& line, const FieldSpec& f, const CardPlace& at);

/// Right-justified text of `value` for field f (always with a decimal point for reals, the
/// shortest form that reads back to within 1e-13 relative, else the most digits that fit).
/// InputError (naming `what`) if the value does not fit the field.
WHIRL_API std::string formatInteger(long value, const FieldSpec& f, const std::string& what);
WHIRL_API std::string formatReal(double value, const FieldSpec& f, const std::string& what);

/// Lays fields out on one card image (trailing blanks removed).
class WHIRL_API CardImage {
 public:
  void put(const FieldSpec& f, const std::string& text);
  void putText(int first, int width, const std::string& text);  ///< left-justified text
  std::string str() const;

 private:
  std::string line_;
};

/// Standard field specs of the card formats used by the deck: column c of 16I5, nth
/// F10.0/E10.4 after the leading integers, ...
WHIRL_API FieldSpec integerField(int index, const std::string& name, const std::string& meaning);  ///< index 0-based, I5
WHIRL_API FieldSpec realField(int first, int width, int decimals, const std::string& name, const std::string& meaning);

}  // namespace whirl::deck
