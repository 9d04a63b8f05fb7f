#include "CoefficientTable.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::plugins::tables {

namespace {

const std::array<const char*, 4> kSuffix = {"xx", "xy", "yx", "yy"};
struct Block {
  const char* prefix;     // full-name prefix
  const char* shorthand;  // isotropic shorthand
  Quantity q;
};
const std::array<Block, 4> kBlocks = {Block{"k", "k", Quantity::Stiffness},
                                      Block{"b", "b", Quantity::Damping},
                                      Block{"k_theta_", "k_theta", Quantity::AngularStiffness},
                                      Block{"b_theta_", "b_theta", Quantity::AngularDamping}};

std::string fmt(double v) { return significant(v, 8); }

}  // namespace

Outside parseOutside(const std::string& text) {
  if (text == "error") return Outside::Error;
  if (text == "clamp") return Outside::Clamp;
  throw InputError("outside = '" + text + "' is not valid; valid: error, clamp");
}

bool coefficientSlots(const std::string& name, std::vector<int>& slots, Quantity& q) {
  slots.clear();
  for (std::size_t b = 0; b < kBlocks.size(); ++b) {
    if (name == kBlocks[b].shorthand) {
      slots = {int(4 * b), int(4 * b + 3)};
      q = kBlocks[b].q;
      return true;
    }
    for (std::size_t e = 0; e < 4; ++e) {
      if (name == std::string(kBlocks[b].prefix) + kSuffix[e]) {
        slots = {int(4 * b + e)};
        q = kBlocks[b].q;
        return true;
      }
    }
  }
  return false;
}

void setSlot(BearingCoefficients& c, int s, double value) {
  Matrix2d* blocks[4] = {&c.K, &c.B, &c.K_angular, &c.B_angular};
  (*blocks[s / 4])((s % 4) / 2, s % 2) = value;
}

CoefficientTable::CoefficientTable(const CsvTable& csv, Outside outside,
                                   const std::vector<std::string>& allowed)
    : file_(csv.file()), outside_(outside) {
  const int speed_col = csv.find("speed");
  if (speed_col < 0) throw InputError(csv.file() + ": the table needs a 'speed' column (rpm or rad/s)");
  const int freq_col = csv.find("frequency");
  const std::vector<std::size_t> first_of_speed = readSpeeds(csv, speed_col, freq_col);
  if (freq_col >= 0) readFrequencies(csv, freq_col, first_of_speed);
  readCoefficients(csv, speed_col, freq_col, allowed);
}

std::vector<std::size_t> CoefficientTable::readSpeeds(const CsvTable& csv, int speed_col, int freq_col) {
  const std::vector<double> speed = csv.si(speed_col, Quantity::Speed);
  std::vector<std::size_t> first_of_speed;  // row index where each speed starts
  for (std::size_t r = 0; r < csv.rowCount(); ++r) {
    if (r == 0 || speed[r] != speed[r - 1]) {
      if (r > 0 && !(speed[r] > speed[r - 1]))
        throw InputError(csv.where(r) + ": speeds must be sorted in increasing order (" +
                         fmt(csv.values(speed_col)[r]) + " after " + fmt(csv.values(speed_col)[r - 1]) + ")");
      first_of_speed.push_back(r);
      spin_.push_back(speed[r]);
    } else if (freq_col < 0) {
      throw InputError(csv.where(r) + ": speed " + fmt(csv.values(speed_col)[r]) +
                       " repeats; a table without a 'frequency' column needs strictly increasing speeds");
    }
  }
  if (spin_.size() < 2)
    throw InputError(csv.file() + ": the table needs at least 2 speeds for spline interpolation (has " +
                     std::to_string(spin_.size()) + ")");
  return first_of_speed;
}

void CoefficientTable::readFrequencies(const CsvTable& csv, int freq_col,
                                       const std::vector<std::size_t>& first_of_speed) {
  const std::size_t n = csv.rowCount();
  const std::vector<double> freq = csv.si(freq_col, Quantity::Frequency);
  const std::size_t per = n / spin_.size();
  if (per * spin_.size() != n || per < 2)
    throw InputError(csv.file() + ": a speed-frequency table must be a full grid with the same >= 2 "
                     "frequencies at every speed (" + std::to_string(n) + " rows, " +
                     std::to_string(spin_.size()) + " speeds)");
  for (std::size_t i = 0; i < spin_.size(); ++i) {
    if (first_of_speed[i] != i * per)
      throw InputError(csv.where(first_of_speed[i]) + ": every speed needs " + std::to_string(per) +
                       " frequency rows");
    for (std::size_t j = 0; j < per; ++j) {
      const std::size_t r = i * per + j;
      if (i == 0) {
        if (j > 0 && !(freq[r] > freq[r - 1]))
          throw InputError(csv.where(r) + ": frequencies must be sorted in increasing order within a speed");
        nu_.push_back(freq[r]);
      } else if (freq[r] != nu_[j]) {
        throw InputError(csv.where(r) + ": frequency " + fmt(csv.values(freq_col)[r]) +
                         " differs from the first speed's grid (" +
                         fmt(csv.values(freq_col)[j]) + "); the table must be a full grid");
      }
    }
  }
}

void CoefficientTable::readCoefficients(const CsvTable& csv, int speed_col, int freq_col,
                                        const std::vector<std::string>& allowed) {
  std::array<int, 4> block_kind = {0, 0, 0, 0};  // 1 full names, 2 shorthand
  std::array<bool, 16> seen{};
  for (std::size_t c = 0; c < csv.columns().size(); ++c) {
    const std::string& name = csv.columns()[c].name;
    if (int(c) == speed_col || int(c) == freq_col) continue;
    std::vector<int> slots;
    Quantity q = Quantity::Dimensionless;
    std::string valid;
    if (allowed.empty()) {
      valid = "speed, frequency, k, b, k_theta, b_theta, kxx..kyy, bxx..byy, k_theta_xx..k_theta_yy, "
              "b_theta_xx..b_theta_yy";
    } else {
      valid = "speed";
      for (const auto& a : allowed) valid += ", " + a;
    }
    const bool ok = coefficientSlots(name, slots, q) &&
                    (allowed.empty() || std::find(allowed.begin(), allowed.end(), name) != allowed.end());
    if (!ok) throw InputError(csv.file() + ": unknown column '" + name + "'; valid: " + valid);
    const int block = slots.front() / 4;
    const int kind = slots.size() == 2 ? 2 : 1;
    if (block_kind[std::size_t(block)] != 0 && block_kind[std::size_t(block)] != kind)
      throw InputError(csv.file() + ": column '" + name +
                       "' mixes an isotropic shorthand with full coefficient names of the same block");
    block_kind[std::size_t(block)] = kind;
    const std::vector<double> v = csv.si(int(c), q);
    for (int s : slots) {
      seen[std::size_t(s)] = true;
      slots_.push_back(s);
      splines_.push_back(slotSplines(v));
    }
  }
  if (slots_.empty()) throw InputError(csv.file() + ": the table has no coefficient column");
}

std::vector<NaturalSpline> CoefficientTable::slotSplines(const std::vector<double>& v) const {
  std::vector<NaturalSpline> per_slot;
  if (nu_.empty()) {
    per_slot.emplace_back(spin_, v);
  } else {
    for (std::size_t i = 0; i < spin_.size(); ++i) {
      std::vector<double> row(v.begin() + long(i * nu_.size()), v.begin() + long((i + 1) * nu_.size()));
      per_slot.emplace_back(nu_, row);
    }
  }
  return per_slot;
}

double CoefficientTable::clamp(double v, const std::vector<double>& grid, const char* what,
                               const char* unit, double to_unit) const {
  // within round-off of an edge (e.g. rpm -> rad/s conversions in another order) is inside
  const double tol = 1e-12 * std::max({std::fabs(grid.front()), std::fabs(grid.back()), 1e-300});
  if (v >= grid.front() - tol && v <= grid.back() + tol) return std::clamp(v, grid.front(), grid.back());
  const std::string msg = file_ + ": " + what + " " + fmt(v * to_unit) + " " + unit +
                          " is outside the table [" + fmt(grid.front() * to_unit) + ", " +
                          fmt(grid.back() * to_unit) + "] " + unit;
  if (outside_ == Outside::Error)
    throw InputError(msg + " (outside = error; extend the table or set outside = clamp)");
  if (!warned_.exchange(true))
    std::cerr << "whirl: warning: " << msg << "; clamped to the table edge (outside = clamp; reported once)\n";
  return std::clamp(v, grid.front(), grid.back());
}

BearingCoefficients CoefficientTable::at(double spin, double nu) const {
  const double s = clamp(spin, spin_, "speed", "rpm", 60.0 / kTwoPi);
  BearingCoefficients c;
  if (nu_.empty()) {
    for (std::size_t k = 0; k < slots_.size(); ++k) setSlot(c, slots_[k], splines_[k][0](s));
    return c;
  }
  const double f = clamp(nu, nu_, "frequency", "Hz", 1.0 / kTwoPi);
  std::vector<double> column(spin_.size());
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    for (std::size_t i = 0; i < spin_.size(); ++i) column[i] = splines_[k][i](f);
    setSlot(c, slots_[k], NaturalSpline(spin_, column)(s));
  }
  return c;
}

}  // namespace whirl::plugins::tables
