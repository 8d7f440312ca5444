// tarsus: evolve environment-specific, 3D-printable robot legs.
// Exit codes: 0 success, 2 bad input (one message naming file, field, value and range),
// 1 internal failure.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tarsus: evolve environment-specific, 3D-printable robot legs"};
  app.set_version_flag("--version", std::string("tarsus ") + tarsus::kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  tarsus::cli::setup_all(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tarsus: error: " << e.what() << "\n";
    return 2;
  } catch (const tarsus::InputError& e) {
    std::cerr << "tarsus: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tarsus: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
