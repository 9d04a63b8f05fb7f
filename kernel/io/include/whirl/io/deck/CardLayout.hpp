#pragma once
/// @file CardLayout.hpp
/// The fields of every card of the report's deck (AFAPL-TR-78-6 Part I, Sec. 3.1), shared
/// by the reader and the writer. Where the OCR of the report is illegible the layout is
/// reconstructed; docs/user-guide.md ("Legacy input decks") lists each reconstruction.
#include <vector>

#include "whirl/io/deck/CardFields.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck::layout {

using Fields = std::vector<FieldSpec>;

WHIRL_API const Fields& card1();   ///< NCASE, KRUN (2I5)
WHIRL_API const Fields& card3();   ///< LSEG LMAT LMAS LBEA LTYP LEXI LPRI (16I5)
WHIRL_API const Fields& card4();   ///< L, 5X, X D1 D2 D3 D4 (I5, 5X, 5F10.0)
WHIRL_API const Fields& card5();   ///< NMAT N DO E G (2I5, 3E10.4)
WHIRL_API const Fields& card6();   ///< L N W P T Y (2I5, 4F10.0)
WHIRL_API const Fields& card7();   ///< L N5 D5x D5y S5x S5y T5x T5y (2I5, 6F10.0)
WHIRL_API FieldSpec listField(int i, const char* name, const char* meaning);  ///< Cards 8, 9, 16A, 16B (16I5)
WHIRL_API const Fields& card10();  ///< LRUN (I5)
WHIRL_API const Fields& card11();  ///< I7 IFRE SPE1 SPE2 (2I5, 2F10.0)
WHIRL_API const Fields& card12();  ///< L I6 XS1 XS2 (2I5, 2F10.0)
WHIRL_API const Fields& card13();  ///< J I8 FR1 FR2 (2I5, 2F10.0)
WHIRL_API const Fields& card14();  ///< IRUN ITYPE IBRG IPRI IDIAG IGEN ISLO IBEG (16I5)
WHIRL_API const Fields& card15();  ///< I NBRG KBRG IREV (4I5)
WHIRL_API const Fields& card15a(); ///< KXX BXX KXY BXY KYX BYX KYY BYY (8E10.4)
WHIRL_API const Fields& card16();  ///< IFORCE IFDATA (2I5)
WHIRL_API const Fields& card16c(); ///< F1 G1 F2 G2 (4E10.4)
WHIRL_API const Fields& card17();  ///< FBRG CBRG (2E20.4; reconstructed)

inline constexpr int kListPerCard = 16;  ///< values per 16I5 card

}  // namespace whirl::deck::layout
