#pragma once
/// @file CardStream.hpp
/// The card images of a deck, read one after the other with their line numbers, and the
/// checks every card shares: a missing card, text outside the card's fields.
#include <string>
#include <vector>

#include "whirl/io/deck/CardFields.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::deck {

class WHIRL_API CardStream {
 public:
  CardStream(const std::string& text, std::string file);

  /// The next card, described as `card` in messages. InputError if the deck ends first
  /// (`why` says which count asked for the card).
  const std::string& next(const std::string& card, const std::string& why = "");
  bool atEnd() const;
  /// InputError if cards remain (after the last card the deck's counts ask for).
  void expectEnd(const std::string& last) const;

  const CardPlace& place() const { return place_; }
  const std::string& file() const { return file_; }

  /// Field readers on the current card.
  long integer(const FieldSpec& f) const { return readInteger(line_, f, place_); }
  double real(const FieldSpec& f) const { return readReal(line_, f, place_); }
  std::string text(int first, int width) const;
  /// InputError if any column of the current card outside `fields` holds text.
  void onlyFields(const std::vector<FieldSpec>& fields) const;
  /// InputError "CARD, columns A-B (NAME): VALUE msg; valid: VALID" for a value the report forbids.
  [[noreturn]] void reject(const FieldSpec& f, const std::string& value, const std::string& msg,
                           const std::string& valid) const;

 private:
  std::vector<std::string> lines_;
  std::string file_;
  std::size_t pos_ = 0;
  std::string line_;
  CardPlace place_;
};

}  // namespace whirl::deck
