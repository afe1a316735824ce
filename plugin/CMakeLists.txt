# c2g2_plugin: puts generated motion on a user's character. Retargeting onto
# glTF skeletons, glTF / BVH export, the built-in mannequin and PNG previews.
# Torch-free by design: it includes no torch header and no offline header
# (sdk/offline); it links c2g2_runtime for formats and motion.
#
#   src/character/  target skeletons: joints, rest pose, forward kinematics
#   src/gltf/       glTF: the shared reader c2g2_gltf (its own CMakeLists.txt,
#                   linked by the viewer too); characters and clips from it,
#                   writing animated .glb/.gltf
#   src/retarget/   retarget maps, auto-detection, the retargeting solver, masks
#   src/bvh/        BVH export of the TED and the character skeleton
#   src/mannequin/  the default character, made by code
#   src/preview/    PNG preview of chosen frames (CPU rasteriser)
#   src/pipeline/   motion file + character → output files, for the CLI
#   src/plugin_capi/ the plugin's part of the C ABI (include/c2g2/c2g2_plugin.h)

add_subdirectory(src/gltf)

add_library(c2g2_plugin STATIC
  src/character/character_skeleton.cpp
  src/gltf/gltf_character.cpp
  src/gltf/gltf_clip.cpp
  src/gltf/gltf_animation_export.cpp
  src/retarget/humanoid_bones.cpp
  src/retarget/retarget_map.cpp
  src/retarget/retarget_presets.cpp
  src/retarget/map_detection.cpp
  src/retarget/rig_structure.cpp
  src/retarget/source_drivers.cpp
  src/retarget/retargeter.cpp
  src/retarget/retarget_plan.cpp
  src/retarget/pose_capture.cpp
  src/retarget/body_capsules.cpp
  src/retarget/body_correction.cpp
  src/retarget/proportion_fit.cpp
  src/retarget/speaker_reference.cpp
  src/retarget/pose_layering.cpp
  src/bvh/bvh_export.cpp
  src/mannequin/mannequin.cpp
  src/preview/preview_render.cpp
  src/pipeline/retarget_job.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/retarget_presets_data.cpp
)
target_include_directories(c2g2_plugin PUBLIC src)
target_link_libraries(c2g2_plugin PUBLIC c2g2_gltf c2g2_runtime glm::glm PRIVATE PkgConfig::STB)

# The presets of assets_schema/retarget_maps/ are compiled in, so --preset
# works wherever the binary is; the files stay the editable source.
file(GLOB c2g2_retarget_presets CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets_schema/retarget_maps/*.json)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/retarget_presets_data.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/retarget_presets_data.cpp
          -DDIR=${PROJECT_SOURCE_DIR}/assets_schema/retarget_maps -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  DEPENDS ${c2g2_retarget_presets} ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  COMMENT "Embedding retarget map presets")

# The plugin's part of the C ABI (include/c2g2/c2g2_plugin.h), built into
# libc2g2.so (sdk/runtime/capi).
target_sources(c2g2_capi PRIVATE src/plugin_capi/capi_character.cpp src/plugin_capi/capi_retarget_map.cpp
                                 src/plugin_capi/capi_clip.cpp src/plugin_capi/capi_pose_retargeter.cpp
                                 src/plugin_capi/capi_retarget_common.cpp)
target_include_directories(c2g2_capi PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(c2g2_capi PRIVATE c2g2_plugin)
add_subdirectory(examples)

# Packages for other tools, built on request (not by `all`):
#   c2g2_python_wheel   build/python/c2g2-*.whl: the Python binding with
#                       libc2g2.so beside the package (plugin/python/build_wheel.py)
#   c2g2_unity_package  build/unity/com.c2g2.gestures: the Unity package with the
#                       C# binding and libc2g2.so (plugin/csharp/unity)
find_program(C2G2_WHEEL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(C2G2_WHEEL_PYTHON)
  add_custom_target(c2g2_python_wheel
                    COMMAND ${C2G2_WHEEL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/build_wheel.py ${PROJECT_BINARY_DIR}/python
                            --library $<TARGET_FILE:c2g2_capi>
                    DEPENDS c2g2_capi COMMENT "Python wheel with libc2g2" VERBATIM)
endif()
# build/plugin/blender/c2g2_blender.zip, built with `all`: the Blender add-on
# (Preferences > Add-ons > Install), which finds this build's libc2g2 and
# models/default unless told otherwise (plugin/blender/make_addon_zip.py).
if(C2G2_WHEEL_PYTHON)
  file(GLOB c2g2_addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blender/c2g2/*.py
                                                ${CMAKE_CURRENT_SOURCE_DIR}/python/c2g2/*.py)
  set(C2G2_BLENDER_ADDON_ZIP ${CMAKE_CURRENT_BINARY_DIR}/blender/c2g2_blender.zip CACHE INTERNAL "")
  add_custom_command(OUTPUT ${C2G2_BLENDER_ADDON_ZIP}
                     COMMAND ${C2G2_WHEEL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/blender/make_addon_zip.py
                             --out ${C2G2_BLENDER_ADDON_ZIP} --library $<TARGET_FILE:c2g2_capi>
                             --model ${PROJECT_SOURCE_DIR}/models/default
                     DEPENDS ${c2g2_addon_sources} ${CMAKE_CURRENT_SOURCE_DIR}/blender/make_addon_zip.py
                     COMMENT "Blender add-on zip" VERBATIM)
  add_custom_target(c2g2_blender_addon ALL DEPENDS ${C2G2_BLENDER_ADDON_ZIP})
endif()
add_custom_target(c2g2_unity_package
                  COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/unity -DLIBRARY=$<TARGET_FILE:c2g2_capi>
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/csharp/unity/assemble_package.cmake
                  DEPENDS c2g2_capi COMMENT "Unity package with the C# binding and libc2g2" VERBATIM)
