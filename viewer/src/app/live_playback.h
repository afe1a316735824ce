// Live mode as the viewer shows it: a LiveStreamJob on the document's
// speech, the playhead running behind the spoken speech by the stream's
// latency (and room for one hop's compute), the streamed pose at the
// playhead put on the character, and the reads that found no pose ready.
#pragma once

#include <cstdint>
#include <memory>

#include "app/take_preview.h"
#include "document/live_stream_job.h"
#include "render/character_pose.h"
#include "render/stick_figure.h"

namespace c2g2::viewer {

class LivePlayback {
 public:
  // Room for one hop's compute between the latency setting and the playhead,
  // in clock seconds (as `c2g2 stream --realtime` plays).
  static constexpr double kComputeAllowanceSeconds = 0.1;

  // Starts streaming; throws std::runtime_error as LiveStreamJob does.
  LivePlayback(ModelHandle model, std::shared_ptr<const std::vector<float>> speech, const LiveStreamSettings& settings);

  const LiveStreamJob& job() const { return *job_; }
  // Refreshed by update().
  const LiveStreamProgress& progress() const { return progress_; }
  LatencySummary latency() const { return summarize_latencies(progress_.latencies); }
  // Once a frame: takes the job's progress, moves the playhead and counts an
  // underrun when the pose it plays is not ready.
  void update();
  // Seconds of speech the playhead trails the clock by.
  double delay_seconds() const { return delay_; }
  double playhead_seconds() const { return playhead_; }
  // Until the playhead has played the whole line (and the stream finished it).
  bool playing() const { return !played_out_; }
  int64_t underruns() const { return underruns_; }

  // The newest ready pose at or before the playhead frame, on `character`
  // and as the stick figure; empty (the rest pose) before the first frame.
  // Retargeted once per frame shown and character (`revision` changes with it).
  struct Pose {
    int64_t frame = -1;
    CharacterPose character;
    StickFigureFrame figure;
  };
  const Pose& pose(const CharacterPreview& character, uint64_t revision);

 private:
  std::unique_ptr<LiveStreamJob> job_;
  LiveStreamProgress progress_;
  double delay_ = 0.0;
  double playhead_ = 0.0;
  bool played_out_ = false;
  int64_t underruns_ = 0;
  int64_t shown_frame_ = -1;  // what the playhead shows: -1 until a pose is ready
  Pose pose_;
  uint64_t posed_revision_ = 0;
};

}  // namespace c2g2::viewer
