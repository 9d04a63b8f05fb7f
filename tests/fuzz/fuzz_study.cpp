// libFuzzer target: the study (INI) reader, StudySettings::loadIni (it reads a path, so the
// input goes through a scratch file), and the accessors the study layer calls on what it read.
// Expected outcome for a bad input: whirl::Error. Anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/StudySettings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = whirl::fuzz::text(data, size);
  whirl::StudySettings study;
  try {
    study.loadIni(whirl::fuzz::scratchFile("study.ini", input));
  } catch (const whirl::Error&) {
    return 0;
  }
  for (const std::string& section : study.sections()) (void)study.section(section, {"run"});
  for (const auto& [key, value] : study.values()) {
    (void)study.words(key, {});
    (void)study.raw(key);
    (void)whirl::splitInstance(value);
    try {
      (void)study.real(key, 0.0);
    } catch (const whirl::Error&) {
    }
  }
  // the first line as a --set assignment
  try {
    study.applyOverride(input.substr(0, input.find('\n')));
  } catch (const whirl::Error&) {
  }
  return 0;
}
