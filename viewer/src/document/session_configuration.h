// Puts a generation job's options, pins and speaker reference on a session
// before a run. Runs on the thread that owns the session.
#pragma once

#include "document/generation_job.h"

namespace c2g2::viewer {

// Throws std::runtime_error naming the option that the SDK refused (e.g. a
// speaker profile file that cannot be read, or a model without a speaker
// decoder when a reference is chosen).
void configure_session(c2g2_session* session, const c2g2_model* model, const GenerationJob& job);

}  // namespace c2g2::viewer
