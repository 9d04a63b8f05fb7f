#pragma once
/// @file Error.hpp
/// The kernel's exception types. Library code never exits; the app maps an exception to
/// one line on stderr and a non-zero exit code. Plugins throw only these types.
#include <stdexcept>
#include <string>

#include "whirl/core/Export.hpp"

namespace whirl {

/// Base of every error Whirl reports.
class WHIRL_API Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what);
  ~Error() override;
};

/// Bad input: a model file, study file, command line option or plugin parameter.
/// The message names the place (file, line, key), the value and what would be valid.
class WHIRL_API InputError : public Error {
 public:
  explicit InputError(const std::string& what);
  ~InputError() override;
};

/// Numerical trouble: no convergence, a singular matrix, a root outside its window.
class WHIRL_API NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what);
  ~NumericalError() override;
};

/// A plugin that cannot be found, loaded or registered.
class WHIRL_API PluginError : public Error {
 public:
  explicit PluginError(const std::string& what);
  ~PluginError() override;
};

}  // namespace whirl
