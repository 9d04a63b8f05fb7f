#include <filesystem>

#include "whirl/core/Error.hpp"
#include "whirl/isolator/analyses/IsolatorAnalyses.hpp"
#include "whirl/rotor/analyses/RotorAnalyses.hpp"
#include "whirl/study/Study.hpp"

namespace whirl {

void registerBuiltInAnalyses(Registry& registry) {
  registerRotorAnalyses(registry);
  isolator::registerIsolatorAnalyses(registry);
}

void loadRegistry(Registry& registry, const std::vector<std::string>& extra_dirs) {
  std::vector<std::filesystem::path> extra;
  for (const auto& d : extra_dirs) {
    if (!std::filesystem::is_directory(d)) throw InputError("--plugin-dir '" + d + "' is not a directory");
    extra.emplace_back(d);
  }
  registerBuiltInAnalyses(registry);
  for (const auto& dir : pluginSearchPath(extra)) registry.loadDirectory(dir);
}

}  // namespace whirl
