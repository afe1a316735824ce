// The c2g2 subcommands. Each registers its options on the CLI11 app and
// returns the callback that runs it.
#pragma once

#include <CLI/CLI.hpp>

namespace c2g2::cli {

void add_generate_command(CLI::App& app);
void add_stream_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_retarget_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_corpus_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_batch_command(CLI::App& app);

}  // namespace c2g2::cli
