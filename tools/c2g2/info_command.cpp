// c2g2 info PACK: what a model pack holds.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "engine/gesture_engine.h"

namespace c2g2::cli {

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe a model pack");
  auto pack = std::make_shared<std::string>();
  cmd->add_option("pack", *pack, "Model pack directory (manifest.json + weights.safetensors)")->required();
  cmd->callback([pack] {
    auto model = GestureModel::load(*pack);
    const ModelPackManifest& m = model->manifest();
    std::printf("model pack     %s\n", pack->c_str());
    std::printf("name           %s\n", m.name.c_str());
    std::printf("skeleton       %s (%lld-dim poses, %lld frames at %g fps, %lld seed frames)\n", m.skeleton.c_str(),
                static_cast<long long>(m.pose_dim), static_cast<long long>(m.n_poses), m.fps,
                static_cast<long long>(m.n_pre_poses));
    std::printf("vq-vae         width %lld, latent %lld, codebook %lld x %lld\n", static_cast<long long>(m.vq_hidden),
                static_cast<long long>(m.latent_dim), static_cast<long long>(m.codebook_size),
                static_cast<long long>(m.latent_dim));
    std::printf("diffusion      width %lld, %lld+%lld blocks, %lld heads, %lld-step linear schedule %g..%g\n",
                static_cast<long long>(m.diff_hidden), static_cast<long long>(m.diff_depth),
                static_cast<long long>(m.diff_decoder_depth), static_cast<long long>(m.diff_heads),
                static_cast<long long>(m.num_steps), m.beta_1, m.beta_T);
    std::printf("prediction     %s, time input %g·β_t\n", diffusion_prediction_name(m.prediction), m.time_input_scale);
    std::printf("guidance       %g (smoothing below t = %lld)\n", m.guidance_scale, static_cast<long long>(m.smoothing_t0));
    if (!model->has_speaker_decoder())
      std::printf("speaker (SRD)  no\n");
    else if (m.srd_max_bone_length_ratio > 0.0)
      std::printf("speaker (SRD)  yes: real-length output available, bone lengths bounded at x%g of the reference\n",
                  m.srd_max_bone_length_ratio);
    else
      std::printf("speaker (SRD)  yes: real-length output available\n");
    std::printf("defaults       %s, %lld steps, seed %llu\n", m.default_sampler.c_str(),
                static_cast<long long>(m.default_steps), static_cast<unsigned long long>(m.default_seed));
    std::printf("parameters     %lld\n", static_cast<long long>(model->parameter_count()));
    std::printf("licence        %s\n", m.licence.c_str());
    std::printf("provenance     %s\n", m.provenance.dump().c_str());
  });
}

}  // namespace c2g2::cli
