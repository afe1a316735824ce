#!/usr/bin/env bash
# Builds the tests under a sanitizer and runs them:
#   tools/sanitize.sh address   AddressSanitizer + UBSan (build-asan/): the unit,
#                               C ABI, plugin and viewer tests
#   tools/sanitize.sh thread    ThreadSanitizer (build-tsan/): the tests that
#                               run the SDK on several threads
# Extra arguments go to ctest (e.g. -R CApi). The configure and test presets
# (CMakePresets.json: asan, tsan) hold the flags and the sanitizer options;
# docs/sanitizers.md says what is covered and why each suppression exists.
# Builds only the test executables it runs, niced, on C2G2_JOBS jobs (2).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
shift || true

# Test executables a run builds, and the ctest selection that runs them.
asan_targets=(
  # sdk/runtime and sdk/offline
  test_audio test_skeleton test_motion test_motion_io test_speaker_profile test_safetensors
  test_model_pack_manifest test_default_model_files test_sampler_plan test_audio_front_end test_bone_length_bound
  test_diffusion_parameterisation test_transformer_dropout test_srd_latent_noise test_gesture_session
  test_take_generation test_model_pack test_fast_noise_predictor test_synthetic test_synthetic_dataset
  test_evaluation test_training test_training_latents test_parameter_average test_training_statistics test_metrics
  test_frechet_distance test_diversity test_mocap_bvh test_mocap_import test_mocap_npz test_dataset
  # the C ABI (the Python binding's test loads libc2g2.so, built with test_capi)
  test_capi_c test_capi test_capi_headers test_capi_plugin test_capi_cpp_wrapper test_capi_frozen_abi
  test_capi_run_options
  # plugin/
  test_retarget_map test_gltf_export test_gltf_reader test_bvh_export test_mannequin test_pose_layering
  test_retarget_job
  # viewer/
  viewer_app_controller_test viewer_app_headless_test viewer_app_window_test viewer_document_test
  viewer_session_file_test viewer_generation_worker_test c2g2_viewer_timeline_math_test c2g2_viewer_waveform_test
  c2g2_viewer_timeline_widget_test c2g2_viewer_audio_test c2g2_viewer_audio_wave_output_test
  viewer_render_golden_image_test viewer_render_gl_loader_test viewer_render_png_file_test
  viewer_render_orbit_camera_test viewer_render_stick_figure_test viewer_render_character_model_test
  viewer_render_osmesa_test viewer_render_viewport_golden_test viewer_render_imgui_headless_test
  viewer_render_textured_character_test viewer_render_glfw_window_test
)
# unit and viewer tests; the slow ones take minutes each under ASan.
asan_selection=(-L "unit|viewer" -LE slow)

tsan_targets=(test_gesture_session test_capi test_capi_run_options test_fast_noise_predictor
              viewer_generation_worker_test viewer_app_controller_test)
# Sessions on several threads, cancels from another thread, the thread team
# of the fused predictor, the viewer's generation worker and its controller.
tsan_selection=(-R "^(Session|CApi|CApiLibrary|RunOptions|FastKernels|FastNoisePredictorVsModule|GenerationWorkerTest|ViewerControllerTest)\.")

case $mode in
  address) preset=asan; targets=("${asan_targets[@]}"); selection=("${asan_selection[@]}") ;;
  thread) preset=tsan; targets=("${tsan_targets[@]}"); selection=("${tsan_selection[@]}") ;;
  *) echo "usage: tools/sanitize.sh address|thread [ctest arguments]" >&2; exit 2 ;;
esac

cmake --preset "$preset" >/dev/null
nice -n 5 cmake --build --preset "$preset" --parallel "${C2G2_JOBS:-2}" --target "${targets[@]}"
run=(ctest --preset "$preset" -j "${C2G2_JOBS:-2}" "${selection[@]}" "$@")
if [[ -z ${DISPLAY:-} ]] && command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}")
fi
"${run[@]}"
