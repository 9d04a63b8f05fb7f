#pragma once
/// @file TomlTable.hpp
/// The one reader of the TOML tables of Whirl's input files (rotor models: ModelReader.cpp;
/// isolated-mass models: IsolatedMassReader.cpp). Internal to whirl::io: toml++ is a private
/// dependency of the library and stays out of its public headers.
///
/// A TomlTable reads the keys of one table through typed getters and remembers every key
/// it was asked for, so that finish() reports a key nobody read, with the valid ones,
/// instead of ignoring it. Every message names "file:line", the key with its table path
/// ("segment[2].length"), the value where there is one and what would be valid:
///   model.toml:12: key 'segment[2].length' = -1 must be positive
///   model.toml:9: missing key 'model.units'
///   model.toml:14: unknown key 'disk[1].mas'; valid: name, station, mass, ...
/// Numbers are TOML integers or floats and must be finite; a getter with a fallback returns
/// it when the key is absent.
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <toml++/toml.h>

#include "whirl/core/Params.hpp"

namespace whirl::io {

/// How a reader writes numbers into its messages (each reader keeps the text it has always
/// printed; ModelReader: 17 significant digits, IsolatedMassReader: the shortest of 15-17
/// digits that reads back exactly).
using NumberText = std::string (*)(double);

class TomlTable {
 public:
  /// @param path the table's name in key names ("model", "bearing[2]"; "" for the root)
  TomlTable(const toml::table& table, std::string file, std::string path, NumberText number_text);

  /// "file:line" of a node of the table, or of the table itself.
  std::string where(const toml::node* n = nullptr) const;
  /// "file:line" of a key (of the table if the key is absent).
  std::string keyWhere(const std::string& key) const { return where(table_.get(key)); }
  /// "path.key".
  std::string keyName(const std::string& key) const;
  /// InputError "file:line: key 'path.key' <msg>" at the key's line (the table's if absent).
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;
  bool has(const std::string& key) const { return table_.contains(key); }
  /// A number as this reader's messages write it.
  std::string show(double v) const { return show_(v); }

  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key);
  double nonNegative(const std::string& key, double fallback);
  /// A number in the file's units, returned in SI after checking it against the SI range
  /// of `spec` (finite too): "file:line: key 'segment[1].length' = 1e+308 is too large;
  /// valid: [3.937007874e-05, 39370.07874] in".
  double real(const std::string& key, const ParamSpec& spec, const Units& u);
  /// real(key, spec, u) or, if the key is absent, `fallback_si`.
  double real(const std::string& key, const ParamSpec& spec, const Units& u, double fallback_si);
  /// InputError at `key` unless `si` (the value `shown` in the file's units) is finite and in
  /// spec's range; `what` names a derived quantity ("" for the key's own value).
  void checkRange(const std::string& key, const std::string& what, double shown, double si, const ParamSpec& spec,
                  const Units& u) const;
  long integer(const std::string& key);
  long integer(const std::string& key, long fallback);
  std::string text(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  /// A string or an array of strings; empty if the key is absent.
  std::vector<std::string> words(const std::string& key);
  /// A list of numbers (a single number counts as a list of one).
  std::vector<double> numbers(const std::string& key);
  /// Station number (1-based in the file) -> 0-based, range-checked against 1..stations.
  int station(const std::string& key, int stations);
  /// Three components [x, y, z]; with allow_scalar a single number means all three.
  Eigen::Vector3d triple(const std::string& key, bool allow_scalar);
  Eigen::Vector3d triple(const std::string& key, bool allow_scalar, const Eigen::Vector3d& fallback);
  /// triple(key, true, fallback) with every component >= 0.
  Eigen::Vector3d nonNegativeTriple(const std::string& key, const Eigen::Vector3d& fallback);
  /// A 3x3 array of finite numbers [[..], [..], [..]].
  Eigen::Matrix3d matrix3(const std::string& key);

  /// Every key not read yet, as raw text parameters for a plugin's parameter list (numbers
  /// as 17 significant digits, booleans as true/false, strings as written); marks them read.
  RawParams rest();
  /// InputError on the first key that was never read, listing `valid`.
  void finish(const std::vector<std::string>& valid) const;

 private:
  /// The node of a key that must be present (marked read); "missing key" otherwise.
  const toml::node& node(const std::string& key);

  const toml::table& table_;
  std::string file_, path_;
  NumberText show_;
  std::set<std::string> read_;
};

/// "a, b, c".
std::string joinList(const std::vector<std::string>& items);
/// The document in `text`; a syntax error is an InputError "name:line: <description>".
toml::table parseToml(const std::string& text, const std::string& name);
/// The document in the file `path` ("<path>: cannot open model file").
toml::table readTomlFile(const std::string& path);
/// InputError "file:line: unknown table 'x'; valid: ..." for a top-level key not in `valid`.
void checkTopLevel(const toml::table& root, const std::string& file, const std::vector<std::string>& valid);
/// The array of tables `[[key]]`, nullptr if absent; InputError if `key` is something else.
const toml::array* arrayOfTables(const toml::table& root, const std::string& key, const std::string& file);

}  // namespace whirl::io
