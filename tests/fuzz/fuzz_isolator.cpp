// libFuzzer target: the isolated-mass model reader (readIsolatedMassText) on arbitrary text.
// Expected outcome for a bad input: whirl::Error. Anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/io/IsolatedMassReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = whirl::fuzz::text(data, size);
  if (whirl::fuzz::knownTomlGuardGap(input) || whirl::fuzz::knownTomlValueGap(input)) return 0;
  try {
    const auto file = whirl::isolator::readIsolatedMassText(input, "fuzz.toml");
    (void)file;
  } catch (const whirl::Error&) {
  }
  return 0;
}
