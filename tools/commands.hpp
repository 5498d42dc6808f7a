// The subcommands of `blast`, each registered on the CLI11 app by its own file.
#pragma once

#include <CLI/CLI.hpp>

namespace blast::tools {

/// Adds `blast run SCENE [--set k=v]... [--plan] [--output DIR] [--quiet]` (or
/// `blast run --resume RUN_DIR`); its callback runs it and gives the process exit code.
void add_run_command(CLI::App& app, int& exit_code);

/// Adds `blast inspect FILE.h5...`: a summary of state files; exit code 1 for a bad file.
void add_inspect_command(CLI::App& app, int& exit_code);

/// Adds `blast replay RUN_DIR [--field F] [--colormap C] [--range a:b] [--window x0:x1,y0:y1]
/// [--steps a:b] [--lineout x0,y0:x1,y1]... [--output DIR]`: frames and lineouts from states.
void add_replay_command(CLI::App& app, int& exit_code);

/// Adds `blast animate RUN_DIR [--field F] [--fps N] [--output FILE]` (ffmpeg; exit code 4
/// when ffmpeg is missing).
void add_animate_command(CLI::App& app, int& exit_code);

/// Adds `blast study STUDY.toml [--output DIR] [--list]`: accuracy against cost (study.csv,
/// study.md, study.png); exit code 2 for a bad study file, 4 when interrupted.
void add_study_command(CLI::App& app, int& exit_code);

/// Adds `blast compare COMPARE.toml [--set k=v]... [--output DIR] [--reuse] [--keys]`: every
/// method and the radial reference, one report folder; exit code 2 for a bad compare file, 3
/// when a method failed, 4 when interrupted.
void add_compare_command(CLI::App& app, int& exit_code);

/// Adds `blast scene-help [--markdown]`.
void add_scene_help_command(CLI::App& app);

}  // namespace blast::tools
