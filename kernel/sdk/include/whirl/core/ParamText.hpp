#pragma once
/// @file ParamText.hpp
/// Parameters as the report prints them: every given parameter with the value the plugin (or
/// analysis) reads, converted to the report's unit system and labelled with its unit.
#include <map>
#include <string>

#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

/// " b=8.565 lbf*s/in k=11420.3 lbf/in file=models/x/coeffs.csv": each parameter of `raw`
/// and of `typed` (values computed by Whirl, SI; e.g. a static load), by name, with a leading
/// space, validated by `schema` from the unit system `written` the raw ones were given in,
/// printed in `shown`. Reals: 6 significant digits and the unit label (none when
/// dimensionless); paths as the plugin opens them; integers, booleans and text as read.
/// InputError if `raw` does not validate (as creating the plugin would).
WHIRL_API std::string describeParams(const ParamSchema& schema, const RawParams& raw, const Units& written,
                                     const Units& shown,
                                     const std::map<std::string, ParamSet::Value>& typed = {});

/// A validated value as text in `shown` units ("8.565 lbf*s/in", "true", "0, 8000 rpm").
WHIRL_API std::string valueText(const ParamSpec& spec, const ParamSet::Value& value, const Units& shown);

}  // namespace whirl
