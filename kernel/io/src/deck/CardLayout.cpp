#include "whirl/io/deck/CardLayout.hpp"

namespace whirl::deck::layout {

namespace {

FieldSpec I(int i, const char* n, const char* m) { return integerField(i, n, m); }
FieldSpec F(int i, const char* n, const char* m) { return realField(11 + 10 * i, 10, 0, n, m); }  // after 2I5
FieldSpec E(int first, int width, const char* n, const char* m) { return realField(first, width, 4, n, m); }

}  // namespace

const Fields& card1() {
  static const Fields f = {I(0, "NCASE", "number of speed groups"), I(1, "KRUN", "execution level: 0 Level I only, 1 Level II")};
  return f;
}
const Fields& card3() {
  static const Fields f = {I(0, "LSEG", "number of shaft segments"), I(1, "LMAT", "number of materials"),
                           I(2, "LMAS", "number of lumped mass stations"), I(3, "LBEA", "number of bearings"),
                           I(4, "LTYP", "vibration type: 1 torsion, 2 bending, 3 both"),
                           I(5, "LEXI", "number of action stations"),
                           I(6, "LPRI", "Level I bearing printout: 0 print, -1 suppress")};
  return f;
}
const Fields& card4() {
  static const Fields f = {I(0, "L", "shaft segment index"), F(0, "X", "segment length [in]"),
                           F(1, "D1", "stiffness inner diameter [in]"), F(2, "D2", "stiffness outer diameter [in]"),
                           F(3, "D3", "mass inner diameter [in]"), F(4, "D4", "mass outer diameter [in]")};
  return f;
}
const Fields& card5() {
  static const Fields f = {I(0, "NMAT", "material index"), I(1, "N", "station where the material starts"),
                           E(11, 10, "DO", "weight density [lb/in^3]"), E(21, 10, "E", "Young's modulus [psi]"),
                           E(31, 10, "G", "shear modulus [psi]")};
  return f;
}
const Fields& card6() {
  static const Fields f = {I(0, "L", "lumped mass index"), I(1, "N", "station of the lumped mass"),
                           F(0, "W", "weight [lb]"), F(1, "P", "polar inertia [lb-in^2]"),
                           F(2, "T", "transverse inertia [lb-in^2]"), F(3, "Y", "CG offset from the station [in]")};
  return f;
}
const Fields& card7() {
  static const Fields f = {I(0, "L", "bearing index"), I(1, "N5", "station of the bearing"),
                           F(0, "D5(L,1)", "vertical (x) misalignment [in]"),
                           F(1, "D5(L,2)", "horizontal (y) misalignment [in]"),
                           F(2, "S5(L,1)", "vertical static lineal stiffness [lb/in]"),
                           F(3, "S5(L,2)", "horizontal static lineal stiffness [lb/in]"),
                           F(4, "T5(L,1)", "vertical static angular stiffness [in-lb/rad]"),
                           F(5, "T5(L,2)", "horizontal static angular stiffness [in-lb/rad]")};
  return f;
}
FieldSpec listField(int i, const char* name, const char* meaning) { return I(i % kListPerCard, name, meaning); }
const Fields& card10() {
  static const Fields f = {I(0, "LRUN", "synchronism: 1 synchronous, 0 asynchronous")};
  return f;
}
const Fields& card11() {
  static const Fields f = {I(0, "I7", "number of speed points"), I(1, "IFRE", "number of frequency groups"),
                           F(0, "SPE1", "lower bound of the speed range [rpm]"),
                           F(1, "SPE2", "upper bound of the speed range [rpm]")};
  return f;
}
const Fields& card12() {
  static const Fields f = {I(0, "L", "bearing index"), I(1, "I6", "1 continue, 0 last card of the speed group"),
                           F(0, "XS(L,1)", "Level I lineal stiffness [lb/in]"),
                           F(1, "XS(L,2)", "Level I angular stiffness [in-lb/rad]")};
  return f;
}
const Fields& card13() {
  static const Fields f = {I(0, "J", "frequency group index"), I(1, "I8", "number of frequency points"),
                           F(0, "FR1", "lower bound of the frequency range [Hz]"),
                           F(1, "FR2", "upper bound of the frequency range [Hz]")};
  return f;
}
const Fields& card14() {
  static const Fields f = {
      I(0, "IRUN", "run mode: 1 critical speeds, 2 unbalance response, 3 asynchronous resonance, "
                   "4 asynchronous response, 5 stability"),
      I(1, "ITYPE", "excitation: 0 whirling, 1 space fixed"), I(2, "IBRG", "number of bearings revised"),
      I(3, "IPRI", "Level II printout: 0 print, -1 suppress"), I(4, "IDIAG", "diagnostics: 0 none, 2 complete"),
      I(5, "IGEN", "damped modes sought (< 0: with iteration record)"),
      I(6, "ISLO", "iteration criterion control"), I(7, "IBEG", "starting values: 0 internal, -1 Card 17")};
  return f;
}
const Fields& card15() {
  static const Fields f = {I(0, "I", "revision index"), I(1, "NBRG", "station of the bearing revised"),
                           I(2, "KBRG", "bearing type: 1 lineal, 2 angular"),
                           I(3, "IREV", "0 previous data, 1 read Card 15A")};
  return f;
}
const Fields& card15a() {
  static const Fields f = {E(1, 10, "KXX", "stiffness"),  E(11, 10, "BXX", "damping"), E(21, 10, "KXY", "stiffness"),
                           E(31, 10, "BXY", "damping"),   E(41, 10, "KYX", "stiffness"), E(51, 10, "BYX", "damping"),
                           E(61, 10, "KYY", "stiffness"), E(71, 10, "BYY", "damping")};
  return f;
}
const Fields& card16() {
  static const Fields f = {I(0, "IFORCE", "number of excited stations"),
                           I(1, "IFDATA", "0 previous data, 1 read Cards 16A-16C")};
  return f;
}
const Fields& card16c() {
  static const Fields f = {E(1, 10, "F1", "in-phase component 1"), E(11, 10, "G1", "90-degree leading component 1"),
                           E(21, 10, "F2", "in-phase component 2"), E(31, 10, "G2", "90-degree leading component 2")};
  return f;
}
const Fields& card17() {
  static const Fields f = {E(1, 20, "FBRG", "starting frequency [Hz]"),
                           E(21, 20, "CBRG", "starting system damping [lb-s/in]")};
  return f;
}

}  // namespace whirl::deck::layout
