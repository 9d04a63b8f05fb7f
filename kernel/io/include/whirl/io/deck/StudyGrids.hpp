#pragma once
/// @file StudyGrids.hpp
/// Reading a converted study back: grid groups "lower:upper:points, ..." and the keys of an
/// analysis instance ("name@label" overrides "name"), as the deck writer needs them.
#include <optional>
#include <string>
#include <vector>

#include "whirl/io/StudySettings.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

struct GridGroup {
  double lo = 0, hi = 0;
  int points = 1;
};

/// "4000:5000:11, 6000:8000:21" -> groups. InputError naming `origin` if malformed.
WHIRL_API std::vector<GridGroup> parseGridGroups(const std::string& text, const std::string& origin);

/// The analysis entry "base@label" of analysis.run and its keys.
class WHIRL_API StudyEntry {
 public:
  StudyEntry(StudySettings& s, const std::string& entry, std::string study);
  const std::string& base() const { return base_; }
  const std::string& label() const { return label_; }
  std::string name() const { return label_.empty() ? base_ : base_ + "@" + label_; }
  /// The instance's value of `key`, else the shared [base] value.
  std::optional<std::string> get(const std::string& key) const;
  std::string required(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;  ///< empty if absent
  std::vector<GridGroup> groups(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;

 private:
  StudySettings& s_;
  std::string base_, label_, study_;
};

}  // namespace whirl::deck
