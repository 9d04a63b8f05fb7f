#pragma once
/// @file RotorDrawing.hpp
/// Inline SVG drawings for the report: the rotor (segments to scale along the axis,
/// diameters exaggerated, disks, bearings, station numbers) and the isolated mass's
/// isolator layout (plan and side views from the isolators table).
#include <string>

#include "whirl/analysis/Results.hpp"
#include "whirl/core/Units.hpp"
#include "whirl/rotor/RotorModel.hpp"
#include "whirl/core/Export.hpp"

namespace whirl::report {

WHIRL_API std::string rotorSvg(const RotorModel& model, const Units& out);

/// From the isolators table (whirl/isolator/IsolatedMassSystem.hpp: positions relative to the
/// CG); "" if it has no rows.
WHIRL_API std::string isolatorLayoutSvg(const Table& isolators);

/// Text escaped for HTML / SVG.
WHIRL_API std::string escapeXml(const std::string& s);

}  // namespace whirl::report
