#include "whirl/isolator/ResponseChannels.hpp"

#include "whirl/isolator/SixDofMatrices.hpp"

namespace whirl::isolator {

ChannelSet standardChannels(const IsolatedMassModel& model, const Matrix6d& MinvK, const Matrix6d& MinvC) {
  ChannelSet s;
  const int n = 12 + 3 * int(model.isolators.size());
  s.rows.setZero(n, 12);
  const auto& dof = dofNames();
  for (int j = 0; j < 6; ++j) {
    s.channels.push_back(Channel{std::string("rel disp ") + dof[std::size_t(j)], ChannelKind::RelativeDisplacement,
                                 j < 3 ? Quantity::Length : Quantity::Angle, j, -1});
    s.rows(j, j) = 1.0;
  }
  for (int j = 0; j < 6; ++j) {
    s.channels.push_back(Channel{std::string("accel ") + dof[std::size_t(j)], ChannelKind::Acceleration,
                                 j < 3 ? Quantity::AccelerationG : Quantity::AngularAcceleration, j, -1});
    s.rows.block<1, 6>(6 + j, 0) = -MinvK.row(j);
    s.rows.block<1, 6>(6 + j, 6) = -MinvC.row(j);
  }
  for (std::size_t i = 0; i < model.isolators.size(); ++i) {
    const Matrix36d T = pointTransform(model.arm(i));
    for (int a = 0; a < 3; ++a) {
      const int row = 12 + 3 * int(i) + a;
      s.channels.push_back(Channel{"isolator " + model.isolators[i].name + " deflection " + "xyz"[a],
                                   ChannelKind::IsolatorDeflection, Quantity::Length, a, int(i)});
      s.rows.block<1, 6>(row, 0) = T.row(a);
    }
  }
  return s;
}

Quantity psdQuantity(Quantity q) {
  switch (q) {
    case Quantity::Length: return Quantity::LengthPsd;
    case Quantity::Angle: return Quantity::AnglePsd;
    case Quantity::AccelerationG: return Quantity::AccelerationPsd;
    case Quantity::AngularAcceleration: return Quantity::AngularAccelerationPsd;
    default: return Quantity::Dimensionless;
  }
}

}  // namespace whirl::isolator
