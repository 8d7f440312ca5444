#pragma once
// Subcommand registry. A cmd_<name>.cpp file defines a setup function that adds its
// subcommand to the CLI11 app and registers it with TARSUS_COMMAND(order, fn); main()
// calls them in `order` (the order of DESIGN §5 in --help).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tarsus/shape/bracket.hpp"

namespace tarsus::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

struct Registrar {
  Registrar(int order, CommandSetup setup);
};

void setup_all(CLI::App& app);

// Prints text to stdout; used for human output so tests can capture it.
void print(const std::string& text);
// Prints one line of progress to stderr (the long analyses: cross, compare, report).
void progress_line(const std::string& line);

// Splits a flag value like "0,20,5" into finite numbers; std::nullopt when an item is empty
// or not a whole finite number, or the text ends in a comma. Callers check count and range
// and throw their own InputError.
std::optional<std::vector<double>> parse_number_list(const std::string& text);

// --bracket and --bracket-config (`tarsus shape`, `tarsus export`): none without --bracket;
// with it the dimensions of the config file (checked) or the built-in ones. InputError when
// the file is bad, or when it is given without --bracket.
std::optional<BracketParams> bracket_option(bool bracket, const std::string& bracket_config);

}  // namespace tarsus::cli

#define TARSUS_CONCAT_INNER(a, b) a##b
#define TARSUS_CONCAT(a, b) TARSUS_CONCAT_INNER(a, b)
#define TARSUS_COMMAND(order, fn) \
  static const ::tarsus::cli::Registrar TARSUS_CONCAT(tarsus_registrar_, __LINE__)(order, fn)
