#include "whirl/io/deck/CardStream.hpp"

#include <sstream>

#include "whirl/core/Error.hpp"

namespace whirl::deck {

CardStream::CardStream(const std::string& text, std::string file) : file_(std::move(file)) {
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines_.push_back(l);
  }
  while (!lines_.empty() && lines_.back().find_first_not_of(' ') == std::string::npos) lines_.pop_back();
  place_.file = file_;
}

const std::string& CardStream::next(const std::string& card, const std::string& why) {
  if (pos_ >= lines_.size())
    throw InputError(file_ + ": " + card + " is missing: the deck ends after line " + std::to_string(lines_.size()) +
                     (why.empty() ? "" : " (" + why + ")"));
  line_ = lines_[pos_++];
  place_ = CardPlace{file_, int(pos_), card};
  return line_;
}

bool CardStream::atEnd() const { return pos_ >= lines_.size(); }

void CardStream::expectEnd(const std::string& last) const {
  if (atEnd()) return;
  throw InputError(file_ + ":" + std::to_string(pos_ + 1) + ": unexpected card '" + lines_[pos_] +
                   "' after the last card the deck's counts call for (" + last +
                   "); a count on an earlier card (LSEG, LMAT, LMAS, LBEA on Card 3, I7/IFRE on Card 11, IBRG/IGEN "
                   "on Card 14) may be smaller than the cards given");
}

std::string CardStream::text(int first, int width) const {
  return fieldText(line_, FieldSpec{first, width, FieldKind::Integer, 0, "", ""});
}

void CardStream::onlyFields(const std::vector<FieldSpec>& fields) const {
  for (std::size_t c = 1; c <= line_.size(); ++c) {
    if (line_[c - 1] == ' ') continue;
    bool inside = false;
    for (const auto& f : fields) inside = inside || (int(c) >= f.first && int(c) <= f.last());
    if (inside) continue;
    std::size_t e = c;
    while (e < line_.size() && line_[e] != ' ') ++e;
    std::string used;
    for (const auto& f : fields)
      used += (used.empty() ? "" : ", ") + std::to_string(f.first) + "-" + std::to_string(f.last()) + " " + f.name;
    throw InputError(place_.file + ":" + std::to_string(place_.line) + ": " + place_.card + ", columns " +
                     std::to_string(c) + "-" + std::to_string(e) + ": '" + line_.substr(c - 1, e - c + 1) +
                     "' lies outside the card's fields (shifted columns or an extra value?); valid fields: " + used);
  }
}

void CardStream::reject(const FieldSpec& f, const std::string& value, const std::string& msg,
                        const std::string& valid) const {
  throw InputError(describe(place_, f) + ": " + value + " " + msg + "; valid: " + valid);
}

}  // namespace whirl::deck
