#include "ContractSupport.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "whirl/study/Study.hpp"

namespace whirl::contract {

namespace fs = std::filesystem;

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();  // never destroyed: the plugins stay loaded for every test
    loadRegistry(*reg, {});
    return reg;
  }();
  return *r;
}

namespace {

std::vector<std::string> caseFiles() {
  std::vector<std::string> files = {std::string(WHIRL_SOURCE_DIR) + "/tests/contract/contract_cases.toml"};
  if (const char* env = std::getenv("WHIRL_CONTRACT_CASES")) {
    std::stringstream ss(env);
    std::string f;
    while (std::getline(ss, f, ':'))
      if (!f.empty()) files.push_back(f);
  }
  return files;
}

/// A TOML value as the text a model file would give for it.
std::string valueText(const toml::node& v) {
  if (auto i = v.value_exact<int64_t>()) return std::to_string(*i);
  if (auto d = v.value_exact<double>()) {
    std::ostringstream os;
    os.precision(17);
    os << *d;
    return os.str();
  }
  if (auto b = v.value_exact<bool>()) return *b ? "true" : "false";
  if (const toml::array* a = v.as_array()) {
    std::string out;
    for (const auto& e : *a) out += (out.empty() ? "" : ", ") + valueText(e);
    return out;
  }
  return v.value_or(std::string());
}

std::string safeLabel(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace

std::vector<std::string> Case::texts(const char* name) const {
  std::vector<std::string> out;
  if (const toml::array* a = entry[name].as_array())
    for (const auto& e : *a) out.push_back(e.value_or(std::string()));
  return out;
}

std::string Case::path(const char* name) const {
  const std::string p = text(name, "");
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

std::vector<Case> cases(const std::string& kind, const std::vector<std::string>& keys) {
  std::vector<Case> out;
  for (const auto& file : caseFiles()) {
    const toml::table root = toml::parse_file(file);
    const toml::array* arr = root[kind].as_array();
    if (!arr) continue;
    for (const auto& node : *arr) {
      const toml::table* t = node.as_table();
      if (!t) continue;
      Case c;
      c.kind = kind;
      c.file = file;
      c.entry = *t;
      c.key = c.text("key", "");
      c.units = Units(Units::parse(c.text("units", "si")));
      if (const toml::table* p = (*t)["params"].as_table()) {
        for (const auto& [k, v] : *p)
          c.params[std::string(k.str())] =
              RawParam{valueText(v), file + ": " + kind + " case '" + c.key + "' key '" + std::string(k.str()) + "'",
                       fs::path(file).parent_path().string()};
      }
      out.push_back(std::move(c));
    }
  }
  for (auto& c : out) c.registered = std::find(keys.begin(), keys.end(), c.key) != keys.end();
  for (const auto& key : keys) {
    bool found = false;
    for (const auto& c : out) found = found || c.key == key;
    if (found) continue;
    Case c;  // checked with its defaults
    c.kind = kind;
    c.key = key;
    out.push_back(std::move(c));
  }
  std::map<std::string, int> count;
  for (auto& c : out) c.label = safeLabel(c.key + "_" + std::to_string(count[c.key]++));
  return out;
}

std::string captureOutput(const std::function<void()>& f) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  char name[] = "/tmp/whirl_contract_outXXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0) throw std::runtime_error("captureOutput: no temporary file");
  const int saved_out = dup(1), saved_err = dup(2);
  dup2(fd, 1);
  dup2(fd, 2);
  auto restore = [&] {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    close(fd);
  };
  try {
    f();
  } catch (...) {
    restore();
    std::remove(name);
    throw;
  }
  restore();
  std::ifstream in(name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::remove(name);
  return text.str();
}

}  // namespace whirl::contract
