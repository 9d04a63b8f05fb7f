#pragma once
/// @file ParamText.hpp
/// Plugin parameters as the report prints them: every given parameter with the value the
/// plugin reads, converted to the report's unit system and labelled with its unit.
#include <string>

#include "whirl/rotor/Pedestal.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/core/Units.hpp"

namespace whirl::app {

/// " b=8.565 lbf*s/in k=11420.3 lbf/in file=models/x/coeffs.csv": each parameter of `raw`
/// (with a leading space), validated by `schema` from the unit system `written` it was given
/// in, printed in `shown`. Reals: 6 significant digits and the unit label (none when
/// dimensionless); paths as the plugin opens them; integers, booleans and text as read.
/// InputError if `raw` does not validate (as creating the plugin would).
std::string describeParams(const ParamSchema& schema, const RawParams& raw, const Units& written,
                           const Units& shown);

/// " on a pedestal: pedestal_mass=22.0462 lb pedestal_k=571015 lbf/in pedestal_b=0 lbf*s/in" in
/// `shown` units (the model file's key names); the angular terms only when one is not zero.
std::string describePedestal(const PedestalProperties& pedestal, const Units& shown);

/// The shortest text that reads back as exactly `v` ("1e-12", not "9.9999999999999998e-13").
std::string shortestText(double v);

}  // namespace whirl::app
