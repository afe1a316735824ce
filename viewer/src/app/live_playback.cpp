#include "app/live_playback.h"

#include <algorithm>
#include <cmath>

#include "render/sdk_sources.h"

namespace c2g2::viewer {

LivePlayback::LivePlayback(ModelHandle model, std::shared_ptr<const std::vector<float>> speech,
                           const LiveStreamSettings& settings)
    : job_(std::make_unique<LiveStreamJob>(std::move(model), std::move(speech), settings)),
      delay_(job_->latency_setting_seconds() + kComputeAllowanceSeconds * settings.speed) {}

void LivePlayback::update() {
  progress_ = job_->progress();
  const double behind = progress_.clock_seconds - delay_;
  const double duration = job_->duration_seconds();
  playhead_ = std::clamp(behind, 0.0, duration);
  played_out_ = progress_.finished && behind >= duration;
  if (behind < 0.0) return;  // nothing to play yet
  const int64_t frame = std::min(job_->line_frames() - 1, int64_t(std::floor(playhead_ * job_->fps())));
  if (frame >= progress_.frames_ready) ++underruns_;  // keep showing the last pose ready
  shown_frame_ = std::min(frame, progress_.frames_ready - 1);
}

const LivePlayback::Pose& LivePlayback::pose(const CharacterPreview& character, uint64_t revision) {
  if (shown_frame_ < 0) {
    pose_ = Pose();
  } else if (shown_frame_ != pose_.frame || revision != posed_revision_) {
    const MotionHandle motion = job_->frame_motion(shown_frame_);
    pose_.frame = shown_frame_;
    pose_.character = sample_clip_pose(retarget(character.character, nullptr, motion).get(), 0.0);
    pose_.figure = stick_figure_motion(motion.get()).frame(0);
    posed_revision_ = revision;
  }
  return pose_;
}

}  // namespace c2g2::viewer
