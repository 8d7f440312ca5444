// tarsus random-genome [--seed N] [-o FILE]: one genome drawn uniformly within the
// encoding's limits (DESIGN §2), as JSON (docs/genome-format.md).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "command.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome_json.hpp"

namespace tarsus::cli {

namespace {

struct RandomGenomeOptions {
  std::uint64_t seed = 1;
  std::string output;
};

void run_random_genome(const RandomGenomeOptions& opt) {
  Rng rng(opt.seed);
  const std::string text = genome_to_json(random_genome(rng));
  if (opt.output.empty() || opt.output == "-") {
    print(text);
  } else {
    write_file_atomic(opt.output, text);
  }
}

void setup_random_genome(CLI::App& app) {
  auto opt = std::make_shared<RandomGenomeOptions>();
  CLI::App* sub = app.add_subcommand(
      "random-genome", "Print a random genome (uniform within the limits) as JSON");
  sub->add_option("--seed", opt->seed, "Random seed, 0 to 2^64-1 (same seed, same genome)")
      ->type_name("N")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            // CLI11 would wrap "-3" around to 2^64-3; accept plain digits only.
            const std::string max = "18446744073709551615";
            const auto first = std::min(s.find_first_not_of('0'), s.size() - 1);
            const std::string digits = s.empty() ? s : s.substr(first);
            if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos ||
                digits.size() > max.size() || (digits.size() == max.size() && digits > max))
              return "value '" + s + "' is not an integer in [0, 18446744073709551615]";
            return {};
          },
          "N"))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output,
                  "Write the genome to FILE (atomically) instead of standard output")
      ->type_name("FILE");
  sub->callback([opt] { run_random_genome(*opt); });
}

}  // namespace

TARSUS_COMMAND(10, setup_random_genome);

}  // namespace tarsus::cli
