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
  int abi = 0;
  try {
    abi = lib.get_alias<AbiFn>("whirl_plugin_abi")();
  } catch (...) {
    throw PluginError(where + ": its whirl_plugin_abi entry threw");
  }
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
    // the plugin's registration is all or nothing: drop what it registered before the throw
    for (auto& [kind, t] : tables_) t->eraseSource(current_source_);
    current_source_ = previous;
    try {
      throw;
    } catch (const PluginError&) {
      throw;  // names the file already (duplicate or invalid key)
    } catch (const std::exception& e) {
      throw PluginError(where + ": its registration failed: " + e.what());
    } catch (...) {
      throw PluginError(where + ": its registration threw a non-standard exception (not derived from std::exception)");
    }
  }
  current_source_ = previous;
}

bool Registry::validKey(const std::string& key) {
  if (key.empty() || key.size() > 64 || !(key[0] >= 'a' && key[0] <= 'z')) return false;
  return std::all_of(key.begin(), key.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

void Registry::checkKey(const char* kind, const std::string& key) const {
  if (validKey(key)) return;
  std::string shown;
  for (char c : key) shown += (c >= ' ' && c <= '~') ? std::string(1, c) : "?";
  throw PluginError(std::string(kind) + " key '" + shown + "' (from " + current_source_ + ") is not a valid key" +
                    (key.empty() ? " (it is empty)" : "") +
                    ": a key is 1 to 64 of a-z, 0-9 and '_', starting with a letter");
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
