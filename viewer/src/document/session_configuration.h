// A generation job as one run: its options (c2g2_run_options) and the
// session state a run reads besides them (pins, speaker reference). Runs on
// the thread that owns the session.
#pragma once

#include "document/generation_job.h"

namespace c2g2::viewer {

// The job's sampler settings, threads and pin radius, for
// c2g2_session_generate_with_options / _inbetween_with_options. The run
// checks them against the model's c2g2_option_limits and names what it refuses.
c2g2_run_options run_options(const GenerationJob& job);

// Puts the job's pins and speaker reference on the session. Throws
// std::runtime_error naming what the SDK refused (e.g. a speaker profile file
// that cannot be read, or a model without a speaker decoder when a reference
// is chosen).
void configure_session(c2g2_session* session, const c2g2_model* model, const GenerationJob& job);

}  // namespace c2g2::viewer
