#include "whirl/isolator/IsolatedMassSystem.hpp"

#include <algorithm>

#include "whirl/core/Error.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::tables::isolators {

const TableSpecPtr& spec() {
  static const TableSpecPtr t = [] {
    const ColumnUnit L = ColumnUnit::of(Quantity::Length), K = ColumnUnit::of(Quantity::Stiffness);
    std::vector<ColumnSpec> c{keyColumn("isolator"), valueColumn("x", L), valueColumn("y", L), valueColumn("z", L),
                              valueColumn("kx", K), valueColumn("ky", K), valueColumn("kz", K)};
    for (const char* a : {"krx", "kry", "krz"}) c.push_back(valueColumn(a, ColumnUnit::of(Quantity::AngularStiffness)));
    for (const char* a : {"cx", "cy", "cz"}) c.push_back(valueColumn(a, ColumnUnit::of(Quantity::Damping)));
    for (const char* a : {"crx", "cry", "crz"}) c.push_back(valueColumn(a, ColumnUnit::of(Quantity::AngularDamping)));
    for (std::size_t i = Krx; i < c.size(); ++i) c[i].optional = true;
    return declareTable("isolators", "Isolators (position relative to the CG, stiffness per axis)", std::move(c));
  }();
  return t;
}

}  // namespace whirl::tables::isolators

namespace whirl::isolator {

IsolatedMassSystem::IsolatedMassSystem(const Registry& registry, IsolatedMassModel model, IsolatedMassSettings settings)
    : registry_(registry), settings_(std::move(settings)), system_(std::move(model)) {
  if (settings_.integrator_section) integrator();
}

IsolatedMassSystem::~IsolatedMassSystem() = default;

const TimeIntegrator& IsolatedMassSystem::integrator() {
  if (!integrator_) {
    integrator_ = registry_.make<TimeIntegrator>(settings_.integrator, settings_.integrator_params, model().units,
                                                 "study [integrator]");
    std::string d = registry_.info<TimeIntegrator>(settings_.integrator).key;
    for (const auto& [k, v] : settings_.integrator_params) d += " " + k + "=" + v.text;
    descriptions_["integrator"] = d + "  (" + registry_.info<TimeIntegrator>(settings_.integrator).source + ")";
  }
  return *integrator_;
}

const TimeIntegrator& IsolatedMassSystem::integrator() const {
  if (!integrator_) throw InputError("no time integrator was prepared for this run (an analysis asks for it in prepare)");
  return *integrator_;
}

std::vector<std::string> IsolatedMassSystem::summary(const std::string& study) const {
  const IsolatedMassModel& m = model();
  const Units& u = settings_.output;
  std::vector<std::string> out;
  out.push_back("Model '" + m.name + "' (" + m.source + "), written in '" + Units::name(m.units.system()) +
                "' units, reported in '" + Units::name(u.system()) + "'; 1 G = " +
                significant(u.fromSI(Quantity::Acceleration, m.units.gravitySI()), 8) + " " + u.label(Quantity::Acceleration));
  auto in = [&](double v) { return significant(u.fromSI(Quantity::Inertia, v)); };
  std::string body = "  rigid body: mass " + significant(u.fromSI(Quantity::Mass, m.mass)) + " " + u.label(Quantity::Mass) +
                     ", inertia about the CG Jxx " + in(m.inertia(0, 0)) + ", Jyy " + in(m.inertia(1, 1)) + ", Jzz " +
                     in(m.inertia(2, 2)) + " " + u.label(Quantity::Inertia);
  if (m.inertia(0, 1) != 0.0 || m.inertia(0, 2) != 0.0 || m.inertia(1, 2) != 0.0)
    body += " (products Jxy " + in(m.inertia(0, 1)) + ", Jxz " + in(m.inertia(0, 2)) + ", Jyz " + in(m.inertia(1, 2)) + ")";
  out.push_back(body);
  std::string damping = "  damping: ";
  if (m.modal_damping.given()) {
    if (m.modal_damping.ratios.size() == 1) {
      damping += "modal, ratio " + significant(m.modal_damping.ratios[0]) + " for all modes (Q = " +
                 significant(0.5 / m.modal_damping.ratios[0]) + ")";
    } else {
      damping += "modal, ratios";
      for (double z : m.modal_damping.ratios) damping += " " + significant(z);
    }
  } else {
    damping += "no modal damping";
  }
  if (m.hasIsolatorDamping()) damping += "; isolator dampers (non-classical damping: complex modes)";
  out.push_back(damping);
  out.push_back("  study: " + (study.empty() ? std::string("(model file [study] tables only)") : study));
  for (const auto& w : m.warnings) out.push_back("  warning: " + w);
  return out;
}

Table IsolatedMassSystem::isolatorTable() const {
  using namespace tables::isolators;
  const IsolatedMassModel& m = model();
  const Units& u = settings_.output;
  const bool rot = std::any_of(m.isolators.begin(), m.isolators.end(), [](const Isolator& i) { return i.rotational_stiffness.any(); });
  const bool dmp = m.hasIsolatorDamping();
  std::vector<int> include;
  if (rot) include.insert(include.end(), {Krx, Kry, Krz});
  if (dmp) include.insert(include.end(), {Cx, Cy, Cz, Crx, Cry, Crz});
  Table t = makeTable(spec(), u, {}, include);
  auto val = [&](Quantity q, double si) { return u.fromSI(q, si) + 0.0; };  // + 0.0: no "-0"
  for (std::size_t i = 0; i < m.isolators.size(); ++i) {
    const Isolator& iso = m.isolators[i];
    const Vector3d r = m.arm(i);
    std::vector<Cell> row{iso.name};
    for (int a = 0; a < 3; ++a) row.emplace_back(val(Quantity::Length, r[a]));
    for (int a = 0; a < 3; ++a) row.emplace_back(val(Quantity::Stiffness, iso.stiffness[a]));
    if (rot)
      for (int a = 0; a < 3; ++a) row.emplace_back(val(Quantity::AngularStiffness, iso.rotational_stiffness[a]));
    if (dmp) {
      for (int a = 0; a < 3; ++a) row.emplace_back(val(Quantity::Damping, iso.damping[a]));
      for (int a = 0; a < 3; ++a) row.emplace_back(val(Quantity::AngularDamping, iso.rotational_damping[a]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace whirl::isolator
