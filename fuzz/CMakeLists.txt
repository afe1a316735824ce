# libFuzzer harnesses for every reader of outside data (docs/fuzzing.md).
# Configured by the top-level C2G2_BUILD_FUZZERS in a build directory of its
# own (tools/fuzz.sh uses build-fuzz with clang): nothing else of the project
# is built there, and no harness loads libtorch, since every reader is
# torch-free. The readers' sources are compiled once into c2g2_fuzz_readers
# with coverage, AddressSanitizer and UBSan; each harness links that with
# libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "C2G2_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

# Every UBSan finding stops the run like a crash, so the fuzzer reports it.
set(c2g2_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-g -O1 -fsanitize=fuzzer-no-link ${c2g2_sanitizers})
add_link_options(${c2g2_sanitizers})

# The glTF container and hierarchy reader, and the SDK's file helpers and
# depth-checked JSON parsing (c2g2_file_io) it brings, as the viewer's
# standalone build makes them.
add_subdirectory(${PROJECT_SOURCE_DIR}/plugin/src/gltf ${CMAKE_CURRENT_BINARY_DIR}/c2g2_gltf)

set(runtime ${PROJECT_SOURCE_DIR}/sdk/runtime)
set(offline ${PROJECT_SOURCE_DIR}/sdk/offline)
set(plugin ${PROJECT_SOURCE_DIR}/plugin/src)
set(viewer ${PROJECT_SOURCE_DIR}/viewer/src)
add_library(c2g2_fuzz_readers STATIC
  ${runtime}/io/model_pack_manifest.cpp
  ${runtime}/io/mapped_file.cpp
  ${runtime}/io/safetensors.cpp
  ${runtime}/motion/bone_vector_check.cpp
  ${runtime}/motion/crc32.cpp
  ${runtime}/motion/dir_vec.cpp
  ${runtime}/motion/motion.cpp
  ${runtime}/motion/motion_c2m.cpp
  ${runtime}/motion/motion_io.cpp
  ${runtime}/motion/motion_json.cpp
  ${runtime}/motion/provenance_json.cpp
  ${runtime}/motion/rotations.cpp
  ${runtime}/motion/skeleton.cpp
  ${runtime}/motion/speaker_profile.cpp
  ${runtime}/motion/ted_expressive_tables.cpp
  ${runtime}/motion/ted_gesture_tables.cpp
  ${runtime}/audio/audio_report.cpp
  ${runtime}/audio/audio_windows.cpp
  ${runtime}/audio/resampler.cpp
  ${runtime}/audio/sound_file.cpp
  ${runtime}/audio/speech_audio.cpp
  ${runtime}/audio/speech_converter.cpp
  ${runtime}/audio/waveform.cpp
  ${runtime}/sampler/generation_plan.cpp
  ${runtime}/sampler/isa_setting.cpp
  ${runtime}/sampler/precision_setting.cpp
  ${runtime}/sampler/kernels/kernel_set.cpp
  # Without C2G2_ONEDNN: the readers never run oneDNN.
  ${runtime}/sampler/kernels/onednn_gemm.cpp
  ${runtime}/sampler/kernels/portable_kernels.cpp
  ${offline}/dataset/clip_dataset.cpp
  ${offline}/dataset/mean_dir_vec.cpp
  ${offline}/mocap/bvh_reader.cpp
  ${offline}/mocap/joint_map.cpp
  ${offline}/mocap/npy_array.cpp
  ${offline}/mocap/npz_archive.cpp
  ${offline}/mocap/smplx_npz.cpp
  ${offline}/training/training_recipe.cpp
  ${plugin}/character/character_skeleton.cpp
  ${plugin}/gltf/gltf_character.cpp
  ${plugin}/gltf/gltf_clip.cpp
  ${plugin}/retarget/humanoid_bones.cpp
  ${plugin}/retarget/retarget_map.cpp
  # The viewer's session and script readers stop short of the C ABI.
  ${viewer}/document/session_file_reader.cpp
  ${viewer}/document/precision_words.cpp
  ${viewer}/app/viewer_script_reader.cpp
)
target_include_directories(c2g2_fuzz_readers PUBLIC ${runtime} ${offline} ${plugin} ${viewer} ${PROJECT_SOURCE_DIR}/sdk/include
                           ${PROJECT_SOURCE_DIR}/plugin/include)
target_link_libraries(c2g2_fuzz_readers PUBLIC c2g2_gltf nlohmann_json::nlohmann_json glm::glm Threads::Threads
                      PkgConfig::SNDFILE PkgConfig::SAMPLERATE PkgConfig::LIBZIP)

# One executable per reader, fuzz_<name> from harnesses/fuzz_<name>.cpp.
set(C2G2_FUZZ_HARNESSES
  safetensors model_pack_manifest motion_json motion_c2m retarget_map speaker_profile seed_pose_pin
  training_recipe clip_dataset_index clip_shard bvh joint_map npy npz_smplx gltf_character speech_audio
  viewer_session viewer_script)
foreach(name ${C2G2_FUZZ_HARNESSES})
  add_executable(fuzz_${name} harnesses/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE c2g2_fuzz_readers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# The seed corpora's writer (tools/fuzz.sh runs it into build-fuzz/corpus).
add_executable(c2g2-fuzz-seeds seed_writer.cpp ${plugin}/mannequin/mannequin.cpp)
target_link_libraries(c2g2-fuzz-seeds PRIVATE c2g2_fuzz_readers)
set_target_properties(c2g2-fuzz-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
