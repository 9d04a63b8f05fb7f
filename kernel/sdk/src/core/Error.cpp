#include "whirl/core/Error.hpp"

namespace whirl {

Error::Error(const std::string& what) : std::runtime_error(what) {}
Error::~Error() = default;
InputError::InputError(const std::string& what) : Error(what) {}
InputError::~InputError() = default;
NumericalError::NumericalError(const std::string& what) : Error(what) {}
NumericalError::~NumericalError() = default;
PluginError::PluginError(const std::string& what) : Error(what) {}
PluginError::~PluginError() = default;

}  // namespace whirl
