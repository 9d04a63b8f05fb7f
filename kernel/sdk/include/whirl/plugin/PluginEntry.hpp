#pragma once
/// @file PluginEntry.hpp
/// Include in exactly ONE translation unit of a plugin (its plugin_entry.cpp) and write
///
///     WHIRL_PLUGIN_ENTRY(my_namespace::register_into)
///
/// where `void register_into(whirl::Registry&)` adds the plugin's implementations. The
/// macro exports the registration function and the kernel ABI version the plugin was
/// built against; the loader refuses a plugin whose ABI version differs.
#include <boost/dll/alias.hpp>

#include "whirl/plugin/Registry.hpp"

namespace whirl::detail {
inline int pluginAbiVersion() { return kKernelAbiVersion; }
}  // namespace whirl::detail

#define WHIRL_PLUGIN_ENTRY(register_fn)                               \
  BOOST_DLL_ALIAS(register_fn, whirl_register_plugin)                 \
  BOOST_DLL_ALIAS(whirl::detail::pluginAbiVersion, whirl_plugin_abi)
