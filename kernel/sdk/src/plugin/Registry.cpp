#include "whirl/plugin/Registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>  // boost 1.74 library_info.hpp misses it under BOOST_DLL_USE_STD_FS

#define BOOST_DLL_USE_STD_FS
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

namespace whirl {

struct Registry::Libraries {
  std::vector<boost::dll::shared_library> keep;
  std::vector<std::filesystem::path> files;
};

Registry::Registry() : libs_(std::make_unique<Libraries>()) {}

Registry::~Registry() {
  // Destroy every factory (plugin code) before the libraries are unloaded.
  tables_.clear();
}

std::vector<PluginInfo> Registry::list() const {
  std::vector<const TableBase*> kinds;
  for (const auto& [name, t] : tables_) kinds.push_back(t.get());
  std::stable_sort(kinds.begin(), kinds.end(), [](const TableBase* a, const TableBase* b) { return a->rank < b->rank; });
  std::vector<PluginInfo> out;
  for (const TableBase* t : kinds) t->collect(out);
  return out;
}

void Registry::loadFile(const std::filesystem::path& file) {
  const std::string where = "plugin '" + file.string() + "'";
  boost::dll::shared_library lib;
  try {
    lib.load(file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError("cannot load " + where + ": " + e.what());
  }
  if (!lib.has("whirl_register_plugin") || !lib.has("whirl_plugin_abi")) {
    throw PluginError(where + " is not a Whirl plugin (no whirl_register_plugin entry)");
  }
  const int abi = lib.get_alias<AbiFn>("whirl_plugin_abi")();
  if (abi != kKernelAbiVersion) {
    throw PluginError(where + " was built against kernel ABI version " + std::to_string(abi) +
                      ", this kernel is version " + std::to_string(kKernelAbiVersion) +
                      "; rebuild the plugin");
  }
  // Keep the library loaded before registering: a throw mid-registration must not unload
  // code that already sits in the tables.
  auto& kept = libs_->keep.emplace_back(std::move(lib));
  libs_->files.push_back(file);
  const std::string previous = current_source_;
  current_source_ = file.string();
  try {
    kept.get_alias<RegisterFn>("whirl_register_plugin")(*this);
  } catch (...) {
    current_source_ = previous;
    throw;
  }
  current_source_ = previous;
}

int Registry::loadDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return 0;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // deterministic registration order
  int n = 0;
  for (const auto& f : files) {
    const auto canonical = std::filesystem::weakly_canonical(f, ec);
    const auto& loaded = libs_->files;
    if (std::any_of(loaded.begin(), loaded.end(), [&](const auto& p) {
          return std::filesystem::weakly_canonical(p, ec) == canonical;
        })) {
      continue;  // the same file reached through two search-path entries
    }
    loadFile(f);
    ++n;
  }
  return n;
}

std::vector<std::filesystem::path> Registry::loadedFiles() const { return libs_->files; }

std::vector<std::filesystem::path> pluginSearchPath(
    const std::vector<std::filesystem::path>& extra_dirs) {
  std::vector<std::filesystem::path> path = extra_dirs;
  if (const char* env = std::getenv("WHIRL_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t colon = s.find(':', start);
      const std::string part = s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!part.empty()) path.emplace_back(part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  std::error_code ec;
  const auto exe_dir = boost::dll::program_location(ec).parent_path();
  if (!ec) path.push_back(exe_dir / ".." / WHIRL_PLUGIN_SUBDIR);
  return path;
}

}  // namespace whirl
