// Widths of one C2G2 configuration. Two are official: TED Expressive (43 joints,
// 126-dim poses, 128-dim latent) and TED Gesture (10 joints, 27-dim, 64-dim).
#pragma once

#include <cstdint>

namespace c2g2::model {

struct ModelDims {
  int64_t pose_dim = 126;       // 3 × bones
  int64_t frames = 34;          // one window
  int64_t seed_frames = 4;
  int64_t vq_hidden = 128;      // VQ encoder/decoder base width ("ch")
  int64_t latent_dim = 128;     // d
  int64_t codebook_size = 1024;
  int64_t audio_dim = 32;       // WavEncoder features per frame
  int64_t speaker_dim = 64;     // SRD speaker code
  int64_t speaker_hidden = 128; // SRD reference-frame embedding width
  int64_t diff_hidden = 256;
  int64_t diff_depth = 4;
  int64_t diff_decoder_depth = 4;
  int64_t diff_heads = 8;

  int64_t context_dim() const { return latent_dim + audio_dim; }     // 160 / 96
  int64_t net_input_dim() const { return latent_dim + 3 + context_dim(); }  // 291 / 163

  static ModelDims ted_expressive() { return ModelDims{}; }
  static ModelDims ted_gesture() {
    ModelDims d;
    d.pose_dim = 27;
    d.vq_hidden = 64;
    d.latent_dim = 64;
    return d;
  }
};

}  // namespace c2g2::model
