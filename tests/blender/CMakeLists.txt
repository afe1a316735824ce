# The Blender add-on in Blender (Debian's 3.4): installed from the zip the build
# makes, headless for the operators as scripts call them, and in a window under
# Xvfb for a run from the interface and its Esc. Skipped (77) without blender.
foreach(test IN ITEMS addon addon_interactive)
  set(gui "")
  if(test STREQUAL "addon_interactive")
    set(gui --gui)
  endif()
  add_test(NAME blender_${test}
           COMMAND ${C2G2_WHEEL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_in_blender.py --zip ${C2G2_BLENDER_ADDON_ZIP}
                   --script ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py --assets ${C2G2_ASSETS_DIR} ${gui})
  set_tests_properties(blender_${test} PROPERTIES SKIP_RETURN_CODE 77 LABELS "blender;tool;slow" TIMEOUT 900
                       ENVIRONMENT_MODIFICATION "C2G2_LIBRARY=unset:;C2G2_MODEL=unset:")
endforeach()
