#pragma once
/// @file TimeHistoryReader.hpp
/// Reads a two-column base-acceleration time history (time [s], acceleration) from a text
/// file: comma, semicolon, tab or space separated; lines starting with '#' and blank lines
/// are ignored; one non-numeric header line is allowed before the first sample. The lines
/// and numbers are read by the one CSV reader (whirl/core/CsvReader.hpp).
#include <string>
#include <vector>

#include "whirl/core/Export.hpp"

namespace whirl::isolator {

struct TimeHistory {
  std::vector<double> time;   ///< [s]
  std::vector<double> accel;  ///< [m/s^2]
  std::string source;
};

/// @param acceleration_factor multiplier from the file's acceleration unit to m/s^2
/// InputError naming file:line for unreadable lines, non-finite values (with the column and
/// the value), fewer than two samples, and times that do not increase strictly.
WHIRL_API TimeHistory readTimeHistory(const std::string& path, double acceleration_factor);
/// The same from text (for tests); `name` is the file name used in messages.
WHIRL_API TimeHistory parseTimeHistory(const std::string& text, const std::string& name,
                                       double acceleration_factor);

/// Any two-column table with a strictly increasing first column, same syntax; `first` and
/// `second` name the columns in messages (e.g. "frequency [Hz]", "PSD [G^2/Hz]"). Values are
/// returned as read (time = first column, accel = second column).
WHIRL_API TimeHistory readTwoColumnTable(const std::string& path, const std::string& first,
                                         const std::string& second);

}  // namespace whirl::isolator
