// plaster: command-line entry; exit 0 ok, 2 bad input (message names file and defect), 1 meshing
// failed (h too coarse), an output could not be written, or an internal error.
#include "mesher/cli/commands.h"
#include "mesher/core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"plaster: closed surface (STL, OFF, OBJ, PLY) to conforming all-hex mesh"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "plaster 0.1.0");
  std::vector<std::pair<CLI::App*, plaster::cli::Action>> commands;
  const auto add = [&](plaster::cli::Action (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    plaster::cli::Action action = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  };
  add(&plaster::cli::add_mesh_command);
  add(&plaster::cli::add_surface_command);
  add(&plaster::cli::add_quality_command);
  add(&plaster::cli::add_merge_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // a malformed command line is bad input too
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
    return 2;
  } catch (const plaster::InputError& e) {
    fmt::print(stderr, "plaster: error: {}\n", e.what());
    return 2;
  } catch (const plaster::Failure& e) {
    fmt::print(stderr, "plaster: error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "plaster: internal error: {}\n", e.what());
    return 1;
  }
}
