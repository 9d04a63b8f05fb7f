#include "whirl/rotor/LevelOne.hpp"

#include <chrono>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>

#include <Eigen/Dense>

#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"

namespace whirl {

namespace {
/// A nominal spring seen as a bearing: constant isotropic stiffness, no damping.
class NominalSpringBearing final : public BearingImpedance {
 public:
  NominalSpringBearing(double k, double kt) {
    c_.K = Matrix2d::Identity() * k;
    c_.K_angular = Matrix2d::Identity() * kt;
  }
  BearingCoefficients coefficients(double, double) const override { return c_; }
  bool hasAngularCoefficients() const override { return !c_.K_angular.isZero(0.0); }

 private:
  BearingCoefficients c_;
};
}  // namespace

std::vector<LateralActionDof> lateralActionDofs(const RotorModel& model) {
  std::vector<LateralActionDof> out;
  for (const auto& a : model.actions) {
    if (a.force) out.push_back({a.station, false});
    if (a.moment) out.push_back({a.station, true});
  }
  return out;
}

namespace {
std::string describeInputs(const RotorModel& m, const std::string& element_id, double nu_max) {
  std::ostringstream os;
  os << std::setprecision(17) << "element " << element_id << " nu_max " << nu_max << "\n";
  for (const auto& x : m.materials) os << "mat " << x.density << " " << x.E << " " << x.G << " " << x.first_segment << "\n";
  for (const auto& x : m.segments)
    os << "seg " << x.length << " " << x.outer_diameter << " " << x.inner_diameter << " " << x.mass_outer_diameter
       << " " << x.mass_inner_diameter << "\n";
  for (const auto& x : m.bodies)
    os << "body " << x.station << " " << x.mass << " " << x.polar << " " << x.transverse << " " << x.cg_offset << "\n";
  for (const auto& x : m.nominal_springs) os << "nom " << x.station << " " << x.k << " " << x.k_theta << "\n";
  for (const auto& x : m.constraints) os << "fix " << x.station << x.deflection << x.slope << x.twist << "\n";
  for (const auto& x : m.actions) os << "act " << x.station << x.torque << x.force << x.moment << "\n";
  std::ostringstream id;
  id << std::hex << std::hash<std::string>{}(os.str());
  return id.str();
}
}  // namespace

LevelOne::LevelOne(const RotorModel& model, const ElementTransfer& element, double nu_max,
                   const std::string& element_id)
    : model_(model), rotor_view_(model.assembled()), dofs_(lateralActionDofs(model)), identity_(describeInputs(model, element_id, nu_max)) {
  if (dofs_.empty())
    throw InputError(model.source + ": Level I needs at least one action station with lateral force "
                     "or moment capability ([[action]] capability = [\"force\"])");
  std::vector<Support> supports;
  for (const auto& k : model.nominal_springs) {
    springs_.push_back(std::make_unique<NominalSpringBearing>(k.k, k.k_theta));
    supports.push_back(Support{k.station, springs_.back().get(), "nominal spring", model.source});
  }
  system_ = std::make_unique<LateralSystem>(model, element, std::move(supports), nu_max);
  for (const auto& d : dofs_) {
    const int node = system_->pointNode(system_->stationPoint(d.station));
    band_dof_.push_back(2 * node + (d.slope ? 1 : 0));
  }
}

LevelOne::~LevelOne() = default;

void LevelOne::impedance(const WhirlPoint& at, Eigen::MatrixXd& Z, WideReal& det, long& neg) const {
  system_->assemble(at, ws_);
  assembled_ = ws_.K;  // the full matrix, kept for the coupling terms
  const int na = int(band_dof_.size());
  for (int d : band_dof_) ws_.K.constrain(d);
  neg = ws_.K.negativeEigenvalueCount(ws_.scratch);
  ws_.K.factorLU();
  det = ws_.K.determinant();
  // Z = K_aa - K_ai K_ii^-1 K_ia, column by column
  Z.resize(na, na);
  const int n = ws_.K.size();
  std::vector<double>& y = ws_.vector;
  for (int j = 0; j < na; ++j) {
    y.assign(std::size_t(n), 0.0);
    const int cj = band_dof_[std::size_t(j)];
    for (int r = std::max(0, cj - 3); r <= std::min(n - 1, cj + 3); ++r) y[std::size_t(r)] = assembled_.get(r, cj);
    for (int d : band_dof_) y[std::size_t(d)] = 0.0;  // K_ia only
    ws_.K.solve(y);
    for (int i = 0; i < na; ++i) {
      const int ri = band_dof_[std::size_t(i)];
      double z = assembled_.get(ri, cj);
      for (int c = std::max(0, ri - 3); c <= std::min(n - 1, ri + 3); ++c) {
        bool action = false;
        for (int d : band_dof_) action = action || d == c;
        if (!action) z -= assembled_.get(ri, c) * y[std::size_t(c)];
      }
      Z(i, j) = z;
    }
  }
  Z = 0.5 * (Z + Z.transpose()).eval();
}

LevelOnePoint LevelOne::evaluate(double spin, double nu) const {
  const auto key = std::make_pair(spin, nu);
  if (auto it = cache_.find(key); it != cache_.end()) {
    ++stats_.reused;
    stats_.seconds_saved += it->second.seconds;
    return it->second.point;
  }
  const auto t0 = std::chrono::steady_clock::now();
  LevelOnePoint p;
  p.spin = spin;
  p.nu = nu;
  impedance({spin, nu, Whirl::Forward}, p.Z[0], p.det_clamped[0], p.neg_clamped[0]);
  if (spin == 0.0) {
    p.Z[1] = p.Z[0];
    p.det_clamped[1] = p.det_clamped[0];
    p.neg_clamped[1] = p.neg_clamped[0];
  } else {
    impedance({spin, nu, Whirl::Backward}, p.Z[1], p.det_clamped[1], p.neg_clamped[1]);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.computed;
  stats_.seconds_computing += seconds;
  cache_[key] = Cached{p, seconds};
  return p;
}

void LevelOne::saveCache(const std::string& path) const {
  std::ostringstream os;
  const std::size_t n = dofs_.size();
  os << "whirl-level1 1 " << identity_ << " " << n << " " << cache_.size() << "\n" << std::setprecision(17);
  for (const auto& [key, c] : cache_) {
    os << key.first << " " << key.second << " " << c.seconds;
    for (int s = 0; s < 2; ++s) {
      os << " " << c.point.det_clamped[s].mantissa << " " << c.point.det_clamped[s].exponent << " "
         << c.point.neg_clamped[s];
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) os << " " << c.point.Z[s](Eigen::Index(i), Eigen::Index(j));
    }
    os << "\n";
  }
  writeFileAtomically(path, os.str());
}

bool LevelOne::loadCache(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  std::string magic, id;
  int version = 0;
  std::size_t n = 0, count = 0;
  in >> magic >> version >> id >> n >> count;
  if (magic != "whirl-level1" || version != 1)
    throw InputError(path + ": not a Whirl Level-I cache file (version 1)");
  if (id != identity_ || n != dofs_.size()) return false;
  for (std::size_t r = 0; r < count; ++r) {
    Cached c;
    double spin = 0, nu = 0;
    in >> spin >> nu >> c.seconds;
    c.point.spin = spin;
    c.point.nu = nu;
    for (int s = 0; s < 2; ++s) {
      in >> c.point.det_clamped[s].mantissa >> c.point.det_clamped[s].exponent >> c.point.neg_clamped[s];
      c.point.Z[s].resize(Eigen::Index(n), Eigen::Index(n));
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) in >> c.point.Z[s](Eigen::Index(i), Eigen::Index(j));
    }
    if (!in) throw InputError(path + ": Level-I cache file is truncated at record " + std::to_string(r + 1));
    cache_[{spin, nu}] = c;
  }
  return true;
}

std::vector<double> LevelOne::pointResponse(double spin, double nu, Whirl s, const Eigen::VectorXd& x) const {
  const WhirlPoint at{spin, nu, s};
  system_->assemble(at, ws_);
  assembled_ = ws_.K;
  const int n = ws_.K.size();
  for (int d : band_dof_) ws_.K.constrain(d);
  ws_.K.factorLU();
  std::vector<double> y(std::size_t(n), 0.0);
  for (std::size_t j = 0; j < band_dof_.size(); ++j) {
    const int cj = band_dof_[j];
    for (int r = std::max(0, cj - 3); r <= std::min(n - 1, cj + 3); ++r)
      y[std::size_t(r)] -= assembled_.get(r, cj) * x(Eigen::Index(j));
  }
  for (std::size_t j = 0; j < band_dof_.size(); ++j) y[std::size_t(band_dof_[j])] = x(Eigen::Index(j));
  ws_.K.solve(y);
  return system_->pointValues(at, y, ws_);
}

}  // namespace whirl
