#pragma once
/// @file StudySettings.hpp
/// Study settings: flat "section.key" values from an INI study file, a model file's [study]
/// tables and --set overrides (later sources override earlier ones, and each override is
/// recorded for the report), each with its origin ("file:line: key 'section.key'", or
/// "--set section.key=value") and the folder relative paths in it are relative to.
/// The study layer hands each section to whoever declares it (an analysis, a plugin, the
/// system) and validates it against that declaration.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"

namespace whirl {

class WHIRL_API StudySettings {
 public:
  /// Read an INI file (sections become key prefixes; readInputFile() opens it). InputError
  /// "file:line: ..." on a line that is no assignment or section, or a key given twice.
  void loadIni(const std::string& path);
  /// Apply "section.key=value" (its origin "--set section.key=value"). InputError if malformed.
  void applyOverride(const std::string& assignment);
  /// @param base_dir directory that relative paths in `value` are relative to
  /// @param where    the place alone ("file:line", "--set k=v"); default: `origin` up to ": key '"
  void set(const std::string& key, const std::string& value, const std::string& origin,
           const std::string& base_dir = "", const std::string& where = "");

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// The value of `key` with its origin and base directory; nullopt if not set.
  std::optional<RawParam> raw(const std::string& key) const;
  /// The value of `key`, or `fallback`.
  std::string text(const std::string& key, const std::string& fallback) const;
  /// A real value (InputError naming the origin if it is not one), or `fallback`.
  double real(const std::string& key, double fallback) const;
  /// A list of words separated by commas or blanks, or `fallback`.
  std::vector<std::string> words(const std::string& key, const std::vector<std::string>& fallback) const;
  /// True if the value of `key` was given with --set.
  bool fromCommandLine(const std::string& key) const;

  /// Every key of [section] (the part of a key before its first '.'; "bearing.B1" keys of a
  /// section keep their dots) as raw parameters, `except` those named.
  RawParams section(const std::string& section, const std::vector<std::string>& except = {}) const;
  /// The sections that have keys, sorted.
  std::vector<std::string> sections() const;
  /// All values (for the results file).
  std::map<std::string, std::string> values() const;
  /// Every value that replaced an earlier one, in order: "--set a.b=3 overrides a.b = '2' of
  /// study.ini:7" (a study file over a model's [study] tables, a --set over either or over an
  /// earlier --set).
  const std::vector<std::string>& overrides() const { return overridden_; }

 private:
  struct Entry {
    std::string value, origin, base_dir;
    std::string where;          ///< the place alone, for the overrides
    bool command_line = false;  ///< from --set (applyOverride)
  };
  std::map<std::string, Entry> values_;
  std::vector<std::string> overridden_;
};

/// Splits "name@label" (an analysis instance) into name and label ("" if none).
WHIRL_API std::pair<std::string, std::string> splitInstance(const std::string& entry);

}  // namespace whirl
