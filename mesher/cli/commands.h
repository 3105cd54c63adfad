// The CLI's subcommands: each registers its options on the app and runs when selected.
#pragma once

#include "front/prepare_surface.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace plaster::cli {

/// A subcommand's action; returns the process exit code (0 ok; errors are thrown).
using Action = std::function<int()>;

/// `plaster quality MESH [--json] [-o OUT]`.
Action add_quality_command(CLI::App& app);

/// `plaster mesh IN -o OUT [--size h] [--layers N] [--report R.json] [--shell-only] [-q]`.
Action add_mesh_command(CLI::App& app);

/// `plaster surface IN -o OUT [--size h] [--feature-angle a] [--quads]`.
Action add_surface_command(CLI::App& app);

/// The surface-preparation options `plaster mesh` and `plaster surface` share: --size and
/// --feature-angle, written into `options`.
void add_surface_options(CLI::App& sub, front::SurfaceOptions& options);

/// A finite number > 0 (CLI11's PositiveNumber let NaN through, which then meant "default").
CLI::Validator positive_number();

/// A file path whose directory exists and is writable, so an output that cannot be written is
/// refused (exit 2) before the work rather than after it.
CLI::Validator writable_file();

/// `plaster merge PAIR -o MERGED [--json]`.
Action add_merge_command(CLI::App& app);

}  // namespace plaster::cli
