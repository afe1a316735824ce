// c2g2: speech in, co-speech gesture motion out.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"c2g2: controllable co-speech gesture generation (C2G2, latent diffusion)"};
  app.require_subcommand(1);
  c2g2::cli::add_generate_command(app);
  c2g2::cli::add_stream_command(app);
  c2g2::cli::add_info_command(app);
  c2g2::cli::add_retarget_command(app);
  c2g2::cli::add_train_command(app);
  c2g2::cli::add_corpus_command(app);
  c2g2::cli::add_eval_command(app);
  c2g2::cli::add_batch_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const c2g2::Error& e) {
    std::fprintf(stderr, "c2g2: error: %s\n", e.what());
    return e.code() == c2g2::ErrorCode::kCancelled ? 130 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "c2g2: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
