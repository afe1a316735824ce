// Builds a model pack from the official implementation's golden weights
// (VQ-VAE, latent diffusion, SRD), for tests that need a real pack.
#pragma once

#include <memory>
#include <string>

#include "io/model_pack_manifest.h"

namespace c2g2::model {
struct ModelPack;
}

namespace c2g2::test {

// The TED Expressive manifest the golden weights correspond to.
ModelPackManifest golden_manifest(const std::string& golden_dir);
std::shared_ptr<model::ModelPack> golden_model_pack(const std::string& golden_dir);
// Saves golden_model_pack() into a fresh temporary directory and returns it.
std::string write_golden_pack(const std::string& golden_dir);

}  // namespace c2g2::test
