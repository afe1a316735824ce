# Tests of sdk/runtime/model/: the networks.
c2g2_add_test(test_audio_front_end SOURCES test_audio_front_end.cpp TORCH LABELS unit)
c2g2_add_test(test_bone_length_bound SOURCES test_bone_length_bound.cpp TORCH LABELS unit)
c2g2_add_test(test_diffusion_parameterisation SOURCES test_diffusion_parameterisation.cpp TORCH LABELS unit)
c2g2_add_test(test_transformer_dropout SOURCES test_transformer_dropout.cpp TORCH LABELS unit)
c2g2_add_test(test_srd_latent_noise SOURCES test_srd_latent_noise.cpp TORCH LABELS unit)
