#include "whirl/rotor/RotorModel.hpp"

#include <cmath>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl {

namespace {
constexpr double kPi = 3.14159265358979323846;
double area(double o, double i) { return kPi / 4.0 * (o * o - i * i); }
double second(double o, double i) { return kPi / 64.0 * (o * o * o * o - i * i * i * i); }
}  // namespace

std::vector<double> RotorModel::stationPositions() const {
  std::vector<double> z(std::size_t(stationCount()), 0.0);
  for (std::size_t k = 0; k < segments.size(); ++k) z[k + 1] = z[k] + segments[k].length;
  return z;
}

const Material& RotorModel::materialOf(int segment) const {
  const Material* m = &materials.front();
  for (const auto& mat : materials)
    if (mat.first_segment <= segment) m = &mat;
  return *m;
}

SegmentSection RotorModel::section(int k) const {
  const Segment& s = segments[std::size_t(k)];
  const Material& m = materialOf(k);
  SegmentSection out;
  out.length = s.length;
  const double Is = second(s.outer_diameter, s.inner_diameter);
  const double Im = second(s.mass_outer_diameter, s.mass_inner_diameter);
  out.EI = m.E * Is;
  out.GJ = m.G * 2.0 * Is;
  out.mu = m.density * area(s.mass_outer_diameter, s.mass_inner_diameter);
  out.rhoI = m.density * Im;
  out.rhoJ = m.density * 2.0 * Im;
  return out;
}

std::vector<int> RotorModel::pieceCounts(const ElementTransfer& element, double nu_max,
                                         const std::string& system) const {
  const std::string where = (source.empty() ? std::string("model") : source) + ": ";
  const std::string window = " system for a window up to " + significant(nu_max / (2.0 * kPi), 6) + " Hz";
  std::vector<int> out;
  long total = 0;
  for (int k = 0; k < int(segments.size()); ++k) {
    const int n = element.pieces(section(k), nu_max);
    if (n < 1) throw PluginError("element returned a piece count < 1");
    if (n > kMaxPiecesPerSegment)
      throw InputError(where + "segment " + std::to_string(k + 1) + " needs more than " +
                       std::to_string(kMaxPiecesPerSegment) + " element pieces in the " + system + window +
                       " (valid: 1.." + std::to_string(kMaxPiecesPerSegment) +
                       " per segment): shorten the segment or lower the window's upper bound");
    total += n;
    if (total > kMaxPiecesTotal)
      throw InputError(where + "segments 1.." + std::to_string(k + 1) + " need more than " +
                       std::to_string(kMaxPiecesTotal) + " element pieces in the " + system + window +
                       " (valid: up to " + std::to_string(kMaxPiecesTotal) +
                       " in all): use fewer segments or lower the window's upper bound");
    out.push_back(n);
  }
  return out;
}

AssembledRotor RotorModel::assembled() const {
  AssembledRotor a;
  for (int k = 0; k < int(segments.size()); ++k) a.segments.push_back(section(k));
  for (const auto& b : bodies) a.bodies.push_back({b.station, b.mass, b.polar, b.transverse, b.cg_offset});
  for (const auto& c : constraints) a.constraints.push_back({c.station, c.deflection, c.slope});
  return a;
}

double RotorModel::totalMass() const {
  double m = 0.0;
  for (int k = 0; k < int(segments.size()); ++k) m += section(k).mu * segments[std::size_t(k)].length;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

double RotorModel::totalBodyPolarInertia() const {
  double ip = 0.0;
  for (const auto& b : bodies) ip += b.polar;
  return ip;
}

void RotorModel::validate() const {
  const std::string where = source.empty() ? std::string("model") : source;
  if (segments.empty()) throw InputError(where + ": the rotor has no segments");
  if (materials.empty()) throw InputError(where + ": the rotor has no material");
  if (materials.front().first_segment != 0)
    throw InputError(where + ": the first material must start at segment 1");
  for (std::size_t i = 1; i < materials.size(); ++i)
    if (materials[i].first_segment <= materials[i - 1].first_segment)
      throw InputError(where + ": material starting segments must increase");
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& s = segments[k];
    const std::string sk = where + ": segment " + std::to_string(k + 1) + ": ";
    if (!(s.length > 0.0)) throw InputError(sk + "length must be positive");
    if (!(s.outer_diameter > 0.0)) throw InputError(sk + "outer diameter must be positive");
    if (!(s.inner_diameter >= 0.0 && s.inner_diameter < s.outer_diameter))
      throw InputError(sk + "inner diameter must satisfy 0 <= inner < outer");
    if (!(s.mass_inner_diameter >= 0.0 && s.mass_inner_diameter <= s.mass_outer_diameter))
      throw InputError(sk + "mass inner diameter must satisfy 0 <= inner <= outer");
  }
  const int n = stationCount();
  auto checkStation = [&](int st, const std::string& what) {
    if (st < 0 || st >= n)
      throw InputError(where + ": " + what + " station " + std::to_string(st + 1) +
                       " is out of range; valid: 1.." + std::to_string(n));
  };
  for (const auto& b : bodies) checkStation(b.station, "rigid body '" + b.name + "'");
  for (const auto& b : bearings) checkStation(b.station, "bearing '" + b.name + "'");
  for (const auto& c : constraints) checkStation(c.station, "constraint");
  for (const auto& k : nominal_springs) checkStation(k.station, "nominal spring");
  for (const auto& a : actions) checkStation(a.station, "action");
  for (const auto& t : torsional_springs) {
    checkStation(t.station, "torsional spring");
    if (!(t.k >= 0.0)) throw InputError(where + ": torsional spring stiffness must be >= 0");
  }
}

}  // namespace whirl
