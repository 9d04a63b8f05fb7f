#pragma once
/// @file Registry.hpp
/// The typed plugin registry (run-time selection). Every implementation of an interface —
/// element, bearing, search, damped search, integrator, analysis — is registered under a key
/// with its ParamSchema (and, for analyses, their AnalysisInfo); configurations select
/// implementations by key. The registry keeps one table per interface kind, created when the
/// first implementation of that kind registers, so an interface needs no entry here: its
/// header specializes InterfaceKind (and InterfaceInfo for a richer record). The registry also
/// owns the shared objects it loaded (declared first, destroyed last), so nothing a plugin
/// made may outlive the Registry.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "whirl/core/Error.hpp"
#include "whirl/core/Export.hpp"
#include "whirl/core/Params.hpp"
#include "whirl/plugin/Guard.hpp"
#include "whirl/plugin/PluginInfo.hpp"
// The interfaces, for the users of the registry (each specializes InterfaceKind):
#include "whirl/analysis/Analysis.hpp"
#include "whirl/bearing/BearingImpedance.hpp"
#include "whirl/element/ElementTransfer.hpp"
#include "whirl/search/DampedEigenStrategy.hpp"
#include "whirl/search/EigenStrategy.hpp"
#include "whirl/time/TimeIntegrator.hpp"

namespace whirl {

/// Bumped whenever an interface, a registry type or a shared struct changes layout.
/// 4: generic registry tables, the Analysis interface, AssembledRotor in DampedSystem.
/// 5: registry tables can drop the entries of a plugin whose registration failed.
constexpr int kKernelAbiVersion = 5;

class WHIRL_API Registry {
 public:
  template <class I> using Factory = std::function<std::unique_ptr<I>(const ParamSet&)>;
  template <class I> using Info = typename InterfaceInfo<I>::type;

  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// Source of what the kernel registers itself (trusted code: not guarded).
  static constexpr const char* kBuiltIn = "(built in)";

  /// Register `key` for interface I. Throws PluginError on a duplicate key or a key that is
  /// not a valid key (validKey).
  template <class I>
  void add(const std::string& key, std::string description, ParamSchema schema, Factory<I> make) {
    Info<I> info;
    info.key = key;
    info.description = std::move(description);
    info.schema = std::move(schema);
    add<I>(std::move(info), std::move(make));
  }
  /// Register with the whole registration record (its key, description and schema set; kind
  /// and source are filled in here).
  template <class I> void add(Info<I> info, Factory<I> make) {
    checkKey(InterfaceKind<I>::name, info.key);
    auto& t = table<I>();
    if (t.entries.count(info.key)) {
      throw PluginError("duplicate " + std::string(InterfaceKind<I>::name) + " key '" + info.key + "' (from " +
                        current_source_ + "; first from " + t.entries.at(info.key).info.source + ")");
    }
    info.kind = InterfaceKind<I>::name;
    info.source = current_source_;
    const std::string key = info.key;
    t.entries.emplace(key, Entry<I>{std::move(info), std::move(make)});
  }

  /// Create the implementation `key` of I from raw parameters (validated, converted to SI
  /// with `units`). `typed` values (SI) replace or add parameters after validation (values a
  /// caller computed, e.g. a bearing's static load). Unknown key: InputError listing the valid keys.
  /// An implementation a plugin file registered is returned guarded (whirl/plugin/Guard.hpp):
  /// its factory and every later call are run in a handler naming the plugin, its file and
  /// `object` (what the kernel calls it in messages, e.g. "bearing left"; "" = `context`).
  template <class I>
  std::unique_ptr<I> make(const std::string& key, const RawParams& raw, const Units& units, const std::string& context,
                          const std::map<std::string, ParamSet::Value>& typed = {}, const std::string& object = {}) const {
    const auto& entry = find<I>(key, context);
    ParamSet params = entry.info.schema.validate(raw, units, context + " (" + InterfaceKind<I>::name + " '" + key + "')");
    for (const auto& [name, value] : typed) params.set(name, value);
    if (entry.info.source == kBuiltIn) return entry.make(params);
    PluginSite site{InterfaceKind<I>::name, key, entry.info.source, object, context};
    std::unique_ptr<I> made = guard::call([&] { return entry.make(params); }, [&] {
      return (context.empty() ? std::string() : context + ": ") + site.plugin();
    });
    return guardPlugin(std::move(made), std::move(site));
  }

  /// True if `key` may be registered: one or more of a-z, 0-9 and '_', starting with a letter,
  /// at most 64 characters (it is written in model and study files and in file names).
  static bool validKey(const std::string& key);

  /// Registration record of one key (InputError if unknown).
  template <class I> const Info<I>& info(const std::string& key) const { return find<I>(key, "").info; }

  /// True if `key` is registered for I.
  template <class I> bool has(const std::string& key) const {
    const TableT<I>* t = tableOrNull<I>();
    return t && t->entries.count(key) != 0;
  }

  /// Keys registered for I, sorted.
  template <class I> std::vector<std::string> keys() const {
    std::vector<std::string> out;
    if (const TableT<I>* t = tableOrNull<I>())
      for (const auto& [k, e] : t->entries) out.push_back(k);
    return out;
  }

  /// Every registered implementation, by kind (InterfaceKind rank) then key.
  std::vector<PluginInfo> list() const;

  /// Load one plugin shared object; PluginError naming the file and the reason on failure.
  void loadFile(const std::filesystem::path& file);
  /// Load every Whirl plugin (*.so exporting the Whirl entry) in a directory; returns the count.
  int loadDirectory(const std::filesystem::path& dir);
  /// Shared objects loaded so far.
  std::vector<std::filesystem::path> loadedFiles() const;

  /// Registration entry point every plugin exports (via WHIRL_PLUGIN_ENTRY).
  using RegisterFn = void(Registry&);
  using AbiFn = int();

 private:
  template <class I> struct Entry {
    Info<I> info;
    Factory<I> make;
  };
  /// One table per interface kind, created on first registration.
  struct TableBase {
    virtual ~TableBase() = default;
    virtual void collect(std::vector<PluginInfo>& out) const = 0;
    /// Drops every entry registered from `source` (a plugin whose registration failed).
    virtual void eraseSource(const std::string& source) = 0;
    int rank = 0;
  };
  template <class I> struct TableT final : TableBase {
    std::map<std::string, Entry<I>> entries;
    void collect(std::vector<PluginInfo>& out) const override {
      for (const auto& [k, e] : entries) out.push_back(e.info);
    }
    void eraseSource(const std::string& source) override {
      for (auto it = entries.begin(); it != entries.end();) it = it->second.info.source == source ? entries.erase(it) : ++it;
    }
  };

  /// PluginError naming the plugin file unless validKey(key).
  void checkKey(const char* kind, const std::string& key) const;

  template <class I> TableT<I>& table() {
    auto& slot = tables_[InterfaceKind<I>::name];
    if (!slot) {
      slot = std::make_unique<TableT<I>>();
      slot->rank = InterfaceKind<I>::rank;
    }
    return static_cast<TableT<I>&>(*slot);
  }
  template <class I> const TableT<I>* tableOrNull() const {
    const auto it = tables_.find(InterfaceKind<I>::name);
    return it == tables_.end() ? nullptr : static_cast<const TableT<I>*>(it->second.get());
  }

  template <class I> const Entry<I>& find(const std::string& key, const std::string& context) const {
    if (const TableT<I>* t = tableOrNull<I>()) {
      const auto it = t->entries.find(key);
      if (it != t->entries.end()) return it->second;
    }
    const std::vector<std::string> valid = keys<I>();
    std::string list;
    for (const auto& k : valid) list += (list.empty() ? "" : ", ") + k;
    throw InputError((context.empty() ? "" : context + ": ") + "unknown " + InterfaceKind<I>::name + " '" + key +
                     "'; valid: " + (list.empty() ? "(none loaded)" : list));
  }

  struct Libraries;                  // Boost.DLL handles; declared FIRST => destroyed LAST
  std::unique_ptr<Libraries> libs_;
  std::string current_source_ = kBuiltIn;
  std::map<std::string, std::unique_ptr<TableBase>> tables_;  // by kind name
};

/// The plugin search path: --plugin-dir entries, then WHIRL_PLUGIN_PATH (colon-separated),
/// then the plugin folder next to the running executable (../lib/whirl/plugins, which is
/// both the build-tree and the install layout).
WHIRL_API std::vector<std::filesystem::path> pluginSearchPath(
    const std::vector<std::filesystem::path>& extra_dirs);

}  // namespace whirl
