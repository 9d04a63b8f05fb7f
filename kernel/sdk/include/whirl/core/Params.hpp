#pragma once
/// @file Params.hpp
/// Self-describing plugin parameters (the MOOSE `validParams` idea): each plugin declares a
/// ParamSchema; raw text values from a model or study file are validated against it into a
/// ParamSet. Unknown names, wrong types and out-of-range values are InputErrors naming the
/// origin, the value and what would be valid. Real values carrying a Quantity are
/// converted to SI with the model's Units on validation; ranges are stated in SI.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Units.hpp"

namespace whirl {

/// Path: a file name; a relative path is resolved against the directory of the file the
/// value came from (RawParam::base_dir), so model folders can be moved as a whole.
/// RealList / TextList: values separated by commas or blanks ("0, 8000", "critical_speeds
/// natural_frequencies"); a RealList's quantity, range and choices apply to every entry.
enum class ParamType { Real, Integer, Boolean, Text, Path, RealList, TextList };

WHIRL_API const char* name(ParamType t);

/// Declaration of one parameter. A name ending in ".*" declares a family of parameters
/// ("bearing.*": bearing.B1, bearing.B2, ...), each validated by this declaration.
struct WHIRL_API ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<std::string> default_value;  ///< none: the parameter is optional-without-default
  Quantity quantity = Quantity::Dimensionless;
  double min = -std::numeric_limits<double>::infinity();  ///< allowed range (SI), inclusive
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  ///< allowed values of a Text parameter or TextList entry (empty: any)
  std::string description;

  bool isPattern() const { return name.size() > 2 && name.compare(name.size() - 2, 2, ".*") == 0; }
  /// True if `key` is this parameter (or one of its family, for a pattern).
  bool matches(const std::string& key) const;
};

/// The valid range of a Real or RealList spec in the units of `units`, as every range error
/// writes it: "[1e-06, 1000] m" (min and max converted from SI, 10 significant digits).
WHIRL_API std::string validRange(const ParamSpec& spec, const Units& units);

/// One raw value as read from a file or the command line.
struct RawParam {
  std::string text;    ///< value as text ("1.5e6", "true", "spline")
  std::string origin;  ///< where it came from, e.g. "model.toml:12 key bearing[0].k"
  std::string base_dir;  ///< directory of the file it came from ("" = current directory)
};
using RawParams = std::map<std::string, RawParam>;

/// Validated values.
class WHIRL_API ParamSet {
 public:
  using Value = std::variant<double, long, bool, std::string, std::vector<double>, std::vector<std::string>>;

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// True if the value was given (not a schema default).
  bool given(const std::string& name) const { return given_.count(name) != 0; }
  /// Where a given value came from ("study.ini: key 'critical_speeds.order'"); "" if not given.
  std::string origin(const std::string& name) const;
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const std::vector<std::string>& words(const std::string& name) const;
  /// real(name) if present, else `fallback`.
  double realOr(const std::string& name, double fallback) const;

  void set(const std::string& name, Value v) { values_[name] = std::move(v); }
  /// A value that was given, with the raw value it came from.
  void setGiven(const std::string& name, Value v, RawParam raw);
  /// The raw value a given parameter came from (text, origin, base directory); nullptr if not given.
  const RawParam* raw(const std::string& name) const;
  const std::map<std::string, Value>& values() const { return values_; }
  /// The names of a pattern family present ("bearing.*" -> bearing.B1, ...), sorted.
  std::vector<std::string> family(const std::string& pattern) const;

 private:
  const Value& at(const std::string& name) const;
  std::map<std::string, Value> values_;
  std::map<std::string, RawParam> given_;
};

/// The parameter list of one plugin.
class WHIRL_API ParamSchema {
 public:
  ParamSchema& add(ParamSpec spec);
  /// Convenience builders.
  ParamSchema& real(const std::string& name, std::optional<double> def, Quantity q,
                    std::string description, double min = -std::numeric_limits<double>::infinity(),
                    double max = std::numeric_limits<double>::infinity());
  ParamSchema& integer(const std::string& name, long def, std::string description,
                       long min = std::numeric_limits<long>::min(),
                       long max = std::numeric_limits<long>::max());
  ParamSchema& boolean(const std::string& name, bool def, std::string description);
  ParamSchema& text(const std::string& name, std::string def, std::vector<std::string> choices,
                    std::string description);
  /// A file path; `def` empty = required-without-default (optional parameter).
  ParamSchema& path(const std::string& name, std::string description);
  /// A list of reals; `def` nullopt = optional without default, {} = the empty list.
  ParamSchema& reals(const std::string& name, std::optional<std::vector<double>> def, Quantity q,
                     std::string description, double min = -std::numeric_limits<double>::infinity(),
                     double max = std::numeric_limits<double>::infinity());
  /// A list of words; `def` nullopt = optional without default.
  ParamSchema& words(const std::string& name, std::optional<std::vector<std::string>> def,
                     std::vector<std::string> choices, std::string description);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  /// The declaration of `name` (or of the pattern family it belongs to); nullptr if none.
  const ParamSpec* find(const std::string& name) const;

  /// Validate raw values (unit system `units`) into a ParamSet with defaults filled in.
  /// @param context names the owner in messages, e.g. "bearing 'B1' (model linear)"
  ParamSet validate(const RawParams& raw, const Units& units, const std::string& context) const;

 private:
  std::vector<ParamSpec> specs_;
};

}  // namespace whirl
