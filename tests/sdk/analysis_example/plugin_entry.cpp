#include "BearingLoadMargin.hpp"
#include "whirl/plugin/PluginEntry.hpp"

WHIRL_PLUGIN_ENTRY(sdk_example::register_into)
