// libFuzzer target for the genome reader: any input either throws InputError or gives a
// genome that is within the limits and survives a round trip through both writer forms.
// Any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/genome/genome_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tarsus::Genome g;
  try {
    g = tarsus::genome_from_json(text, "fuzz");
  } catch (const tarsus::InputError&) {
    return 0;  // refused with a message: fine
  }
  tarsus::validate(g, tarsus::GenomeLimits{});  // throws (and so aborts) if not within limits
  const std::string line = tarsus::genome_to_json(g, -1);
  if (!(tarsus::genome_from_json(line, "fuzz-line") == g)) std::abort();
  if (!(tarsus::genome_from_json(tarsus::genome_to_json(g), "fuzz-pretty") == g)) std::abort();
  if (tarsus::genome_to_json(tarsus::genome_from_json(line), -1) != line) std::abort();
  return 0;
}
