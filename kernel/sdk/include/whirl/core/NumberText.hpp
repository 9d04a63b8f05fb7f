#pragma once
/// @file NumberText.hpp
/// The one number formatter of Whirl: every number written to a file, a table or a message
/// goes through these functions (std::to_chars underneath: no streams, no locale). Each
/// form is defined by the text it produces:
///   shortest(v)       the shortest text that reads back as exactly v ("1e-12", "0.1"; the
///                     CSV and JSON columns: 4000, not 4000.0000000000000)
///   exact(v)          17 significant digits, C's "%.17g"
///   significant(v, p) p significant digits, C's "%.*g" (the text report; what an
///                     ostream with setprecision(p) prints)
///   fixed(v, d)       d decimals, C's "%.*f" (timings)
///   roundTrip(v)      the fewest of 15, 16 or 17 significant digits ("%.*g") that read back as
///                     exactly v: plain decimals where shortest() would switch to an exponent
///                     ("100000", not "1e+05"), as model values are echoed in messages
/// Non-finite values give "nan", "inf", "-inf".
#include <string>

#include "whirl/core/Export.hpp"

namespace whirl {

WHIRL_API std::string shortest(double v);
WHIRL_API std::string exact(double v);
WHIRL_API std::string significant(double v, int digits = 6);
WHIRL_API std::string fixed(double v, int decimals);
WHIRL_API std::string roundTrip(double v);

/// Appends the same texts to `out` (no temporary string: the writers' hot path).
WHIRL_API void appendExact(std::string& out, double v);
WHIRL_API void appendShortest(std::string& out, double v);
WHIRL_API void appendSignificant(std::string& out, double v, int digits);

}  // namespace whirl
