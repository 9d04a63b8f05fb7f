#include "TomlTable.hpp"

#include <cmath>
#include <filesystem>

#include "TomlGuard.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/core/Files.hpp"
#include "whirl/core/NumberText.hpp"

namespace whirl::io {

TomlTable::TomlTable(const toml::table& table, std::string file, std::string path, NumberText number_text)
    : table_(table), file_(std::move(file)), path_(std::move(path)), show_(number_text) {}

std::string TomlTable::where(const toml::node* n) const {
  const auto& src = n ? n->source() : table_.source();
  return file_ + ":" + std::to_string(src.begin.line);
}

std::string TomlTable::keyName(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void TomlTable::fail(const std::string& key, const std::string& msg) const {
  throw InputError(where(table_.get(key)) + ": key '" + keyName(key) + "' " + msg);
}

const toml::node& TomlTable::node(const std::string& key) {
  read_.insert(key);
  const toml::node* n = table_.get(key);
  if (!n) throw InputError(where() + ": missing key '" + keyName(key) + "'");
  return *n;
}

double TomlTable::number(const std::string& key) {
  const toml::node& n = node(key);
  const auto v = n.value<double>();
  if (!v || !(n.is_integer() || n.is_floating_point())) fail(key, "must be a number");
  if (!std::isfinite(*v)) fail(key, "= " + show(*v) + " must be finite");
  return *v;
}

double TomlTable::number(const std::string& key, double fallback) {
  return has(key) ? number(key) : (read_.insert(key), fallback);
}

double TomlTable::positive(const std::string& key) {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "= " + show(v) + " must be positive");
  return v;
}

double TomlTable::nonNegative(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (!(v >= 0.0)) fail(key, "= " + show(v) + " must be >= 0");
  return v;
}

namespace {
/// What is wrong with `si` (SI, from the value `shown` in the file's units) against spec's range.
std::string complaint(double shown, double si, const ParamSpec& spec) {
  if (!std::isfinite(shown)) return "must be finite";
  if (!(si <= spec.max)) return "is too large";  // also a finite value that overflows in SI
  if (spec.min > 0.0 && !(si > 0.0)) return "must be positive";
  if (spec.min == 0.0) return "must be >= 0";
  return "is too small";
}
}  // namespace

void TomlTable::checkRange(const std::string& key, const std::string& what, double shown, double si,
                           const ParamSpec& spec, const Units& u) const {
  if (std::isfinite(si) && si >= spec.min && si <= spec.max) return;
  const std::string why = complaint(shown, si, spec) + "; valid: " + validRange(spec, u);
  fail(key, what.empty() ? "= " + show(shown) + " " + why : "gives " + what + " " + show(shown) + ", which " + why);
}

double TomlTable::real(const std::string& key, const ParamSpec& spec, const Units& u) {
  const toml::node& n = node(key);
  const auto v = n.value<double>();
  if (!v || !(n.is_integer() || n.is_floating_point())) fail(key, "must be a number; valid: " + validRange(spec, u));
  const double si = u.toSI(spec.quantity, *v);
  checkRange(key, "", *v, si, spec, u);
  return si;
}

double TomlTable::real(const std::string& key, const ParamSpec& spec, const Units& u, double fallback_si) {
  return has(key) ? real(key, spec, u) : (read_.insert(key), fallback_si);
}

long TomlTable::integer(const std::string& key) {
  const toml::node& n = node(key);
  if (auto v = n.value<int64_t>(); v && n.is_integer()) return long(*v);
  fail(key, "must be an integer");
}

long TomlTable::integer(const std::string& key, long fallback) {
  return has(key) ? integer(key) : (read_.insert(key), fallback);
}

std::string TomlTable::text(const std::string& key) {
  if (auto v = node(key).value<std::string>()) return *v;
  fail(key, "must be a string");
}

std::string TomlTable::text(const std::string& key, const std::string& fallback) {
  return has(key) ? text(key) : (read_.insert(key), fallback);
}

std::vector<std::string> TomlTable::words(const std::string& key) {
  read_.insert(key);
  std::vector<std::string> out;
  const toml::node* n = table_.get(key);
  if (!n) return out;
  if (auto s = n->value<std::string>()) return {*s};
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be a string or an array of strings");
  for (const auto& e : *a) {
    auto s = e.value<std::string>();
    if (!s) fail(key, "must be an array of strings");
    out.push_back(*s);
  }
  return out;
}

std::vector<double> TomlTable::numbers(const std::string& key) {
  const toml::node& n = node(key);
  if (n.is_integer() || n.is_floating_point()) return {number(key)};
  const toml::array* a = n.as_array();
  if (!a) fail(key, "must be a number or an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    auto v = e.value<double>();
    if (!v || !(e.is_integer() || e.is_floating_point())) fail(key, "must be an array of numbers");
    if (!std::isfinite(*v)) fail(key, "must contain finite numbers");
    out.push_back(*v);
  }
  return out;
}

int TomlTable::station(const std::string& key, int stations) {
  const long s = integer(key);
  if (s < 1 || s > stations)
    fail(key, "= " + std::to_string(s) + " is out of range; valid: 1.." + std::to_string(stations));
  return int(s - 1);
}

Eigen::Vector3d TomlTable::triple(const std::string& key, bool allow_scalar) {
  const auto v = numbers(key);
  if (v.size() == 1 && allow_scalar) return Eigen::Vector3d::Constant(v[0]);
  if (v.size() != 3)
    fail(key, "must be an array of three numbers [x, y, z]" + std::string(allow_scalar ? " or one number" : "") +
                  "; " + std::to_string(v.size()) + " given");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d TomlTable::triple(const std::string& key, bool allow_scalar, const Eigen::Vector3d& fallback) {
  return has(key) ? triple(key, allow_scalar) : (read_.insert(key), fallback);
}

Eigen::Vector3d TomlTable::nonNegativeTriple(const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d v = triple(key, true, fallback);
  for (int i = 0; i < 3; ++i)
    if (v[i] < 0.0) fail(key, "component " + std::string(1, "xyz"[i]) + " = " + show(v[i]) + " must be >= 0");
  return v;
}

Eigen::Matrix3d TomlTable::matrix3(const std::string& key) {
  const std::string shape = "must be a 3x3 array of numbers [[..], [..], [..]]";
  const toml::array* rows = node(key).as_array();
  if (!rows || rows->size() != 3) fail(key, shape);
  Eigen::Matrix3d m;
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::array* r = (*rows)[i].as_array();
    if (!r || r->size() != 3) fail(key, shape);
    for (std::size_t j = 0; j < 3; ++j) {
      auto v = (*r)[j].value<double>();
      if (!v || !std::isfinite(*v)) fail(key, "must be a 3x3 array of finite numbers");
      m(Eigen::Index(i), Eigen::Index(j)) = *v;
    }
  }
  return m;
}

RawParams TomlTable::rest() {
  RawParams out;
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (read_.count(key)) continue;
    read_.insert(key);
    std::string txt;
    if (auto d = v.value<double>(); d && (v.is_floating_point() || v.is_integer())) {
      txt = v.is_integer() ? std::to_string(*v.value<int64_t>()) : exact(*d);
    } else if (auto b = v.value<bool>()) {
      txt = *b ? "true" : "false";
    } else if (auto s = v.value<std::string>()) {
      txt = *s;
    } else {
      fail(key, "must be a number, boolean or string");
    }
    out[key] = RawParam{txt, where(&v) + ": key '" + keyName(key) + "'",
                        std::filesystem::path(file_).parent_path().string()};
  }
  return out;
}

void TomlTable::finish(const std::vector<std::string>& valid) const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!read_.count(key))
      throw InputError(where(&v) + ": unknown key '" + keyName(key) + "'; valid: " + joinList(valid));
  }
}

std::string joinList(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

toml::table parseToml(const std::string& text, const std::string& name) {
  guardTomlText(text, name);  // toml++ 3.3.0 defects (TomlGuard.hpp)
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
}

toml::table readTomlFile(const std::string& path) {
  return parseToml(readInputFile(path, "model file"), path);
}

void checkTopLevel(const toml::table& root, const std::string& file, const std::vector<std::string>& valid) {
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& s : valid) ok = ok || s == key;
    if (!ok)
      throw InputError(file + ":" + std::to_string(v.source().begin.line) + ": unknown table '" + key +
                       "'; valid: " + joinList(valid));
  }
}

const toml::array* arrayOfTables(const toml::table& root, const std::string& key, const std::string& file) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(file + ":" + std::to_string(n->source().begin.line) + ": '" + key +
                     "' must be an array of tables ([[" + key + "]])");
  return a;
}

}  // namespace whirl::io
