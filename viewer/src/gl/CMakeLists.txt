# c2g2_viewer_gl: the OpenGL 3.3 core function loader (no GL library is
# linked; functions come from the context's get-proc-address).
add_library(c2g2_viewer_gl STATIC gl_functions.cpp gl_info.cpp)
target_include_directories(c2g2_viewer_gl PUBLIC ${C2G2_VIEWER_ROOT}/viewer/src)
target_compile_features(c2g2_viewer_gl PUBLIC cxx_std_17)
target_compile_options(c2g2_viewer_gl PRIVATE -Wall -Wextra)

# c2g2_viewer_imgui_gl: Dear ImGui 1.86 with the GLFW platform backend and
# the OpenGL3 renderer backend running on c2g2_viewer_gl, both compiled from
# Debian's unmodified backend sources.
#
# The duplicate-symbol question: Debian's static libimgui.a holds the ImGui
# core *and* prebuilt copies of the backends (imgui_impl_opengl3.o with its
# own gl3w loader, which only knows libGL and so cannot run on OSMesa).
# Linking it next to our copies defines ImGui_ImplOpenGL3_* twice, and which
# copy a program got would depend on link order: an archive member is pulled
# in for the first still-undefined symbol it defines, so with libimgui.a
# earlier on the line (any target linking ${IMGUI_LIBRARY} directly does
# that) the prebuilt gl3w backend would silently win. Our copies therefore
# get their own names: every public backend function is renamed with a
# c2g2_ prefix by compile definitions that are PUBLIC, so the backend
# sources and every consumer that includes <imgui_impl_opengl3.h> or
# <imgui_impl_glfw.h> agree on the new names. Code keeps writing
# ImGui_ImplOpenGL3_Init(...); it calls our copy, nothing references the
# prebuilt backend objects, and the linker never pulls them out of
# libimgui.a, whatever the link order. The ImGui core still comes from
# libimgui.a (one copy).
set(IMGUI_BACKENDS_SOURCE_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Dear ImGui backend sources (Debian libimgui-dev)")
find_file(IMGUI_OPENGL3_BACKEND_SOURCE imgui_impl_opengl3.cpp PATHS ${IMGUI_BACKENDS_SOURCE_DIR} NO_DEFAULT_PATH REQUIRED)
find_file(IMGUI_GLFW_BACKEND_SOURCE imgui_impl_glfw.cpp PATHS ${IMGUI_BACKENDS_SOURCE_DIR} NO_DEFAULT_PATH REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)  # Debian's ImGui core uses the system stb_truetype / stb_rect_pack

set(imgui_backend_functions
  ImGui_ImplOpenGL3_Init ImGui_ImplOpenGL3_Shutdown ImGui_ImplOpenGL3_NewFrame ImGui_ImplOpenGL3_RenderDrawData
  ImGui_ImplOpenGL3_CreateFontsTexture ImGui_ImplOpenGL3_DestroyFontsTexture
  ImGui_ImplOpenGL3_CreateDeviceObjects ImGui_ImplOpenGL3_DestroyDeviceObjects
  ImGui_ImplGlfw_InitForOpenGL ImGui_ImplGlfw_InitForVulkan ImGui_ImplGlfw_InitForOther ImGui_ImplGlfw_Shutdown
  ImGui_ImplGlfw_NewFrame ImGui_ImplGlfw_WindowFocusCallback ImGui_ImplGlfw_CursorEnterCallback
  ImGui_ImplGlfw_MouseButtonCallback ImGui_ImplGlfw_ScrollCallback ImGui_ImplGlfw_KeyCallback
  ImGui_ImplGlfw_CharCallback ImGui_ImplGlfw_MonitorCallback)
set(imgui_backend_renames "")
foreach(function IN LISTS imgui_backend_functions)
  list(APPEND imgui_backend_renames "${function}=c2g2_${function}")
endforeach()

add_library(c2g2_viewer_imgui_gl STATIC imgui_impl_opengl3_custom_loader.cpp ${IMGUI_GLFW_BACKEND_SOURCE})
target_include_directories(c2g2_viewer_imgui_gl PUBLIC ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_compile_definitions(c2g2_viewer_imgui_gl
  PUBLIC ${imgui_backend_renames}
  PRIVATE C2G2_IMGUI_OPENGL3_BACKEND_SOURCE="${IMGUI_OPENGL3_BACKEND_SOURCE}")
target_link_libraries(c2g2_viewer_imgui_gl PUBLIC c2g2_viewer_gl ${IMGUI_LIBRARY} ${STB_LIBRARY} glfw)
