#pragma once
/// @file RotorDrawing.hpp
/// Inline SVG drawings for the report: the rotor (segments to scale along the axis,
/// diameters exaggerated, disks, bearings, station numbers) and the isolated mass's
/// isolator layout (plan and side views from the isolators table).
#include <string>

#include "ResultTable.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/RotorModel.hpp"

namespace whirl::app {

std::string rotorSvg(const RotorModel& model, const Units& out);

/// From a table with columns isolator, x, y, z (positions relative to the CG); "" if absent.
std::string isolatorLayoutSvg(const ResultTable& isolators);

/// Text escaped for HTML / SVG.
std::string escapeXml(const std::string& s);

}  // namespace whirl::app
