# Conformance against the official implementation's tensors (../shared/golden).
# test_model_pack and test_fast_noise_predictor also hold tests that need no
# golden data (labelled unit).
c2g2_add_test(test_vqvae_conformance SOURCES test_vqvae_conformance.cpp TORCH LABELS golden)
c2g2_add_test(test_latent_diffusion_conformance SOURCES test_latent_diffusion_conformance.cpp TORCH LABELS golden LIBS c2g2_test_golden_pack)
c2g2_add_test(test_sampler_conformance SOURCES test_sampler_conformance.cpp TORCH LABELS golden
              TEST_LABELS "Official500StepLoop" slow LIBS c2g2_test_golden_pack)
c2g2_add_test(test_model_pack SOURCES test_model_pack.cpp TORCH
              LABELS unit TEST_LABELS "^ModelPackLayout|OfficialCheckpoint|^ModelPackLoading.SaveAndLoad" golden
              LIBS c2g2_test_golden_pack)
c2g2_add_test(test_fast_noise_predictor SOURCES test_fast_noise_predictor.cpp TORCH
              LABELS unit TEST_LABELS Conformance golden LIBS c2g2_test_golden_pack)
