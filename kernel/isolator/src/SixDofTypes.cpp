#include "whirl/isolator/SixDofTypes.hpp"

#include <cctype>

#include "whirl/core/Error.hpp"

namespace whirl::isolator {

const char* axisName(Axis a) {
  switch (a) {
    case Axis::X: return "x";
    case Axis::Y: return "y";
    case Axis::Z: return "z";
  }
  return "?";
}

Axis parseAxis(const std::string& text, const std::string& origin) {
  std::string t;
  for (char c : text) t += char(std::tolower(static_cast<unsigned char>(c)));
  if (t == "x") return Axis::X;
  if (t == "y") return Axis::Y;
  if (t == "z") return Axis::Z;
  throw InputError(origin + " = '" + text + "' is not an axis; valid: x, y, z");
}

const std::array<const char*, 6>& dofNames() {
  static const std::array<const char*, 6> names = {"x", "y", "z", "rx", "ry", "rz"};
  return names;
}

}  // namespace whirl::isolator
