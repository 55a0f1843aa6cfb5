# engine/: GL contexts and plumbing (gl/), the scene graph and its file formats (scene/, io/),
# and the nusselt command line (cli/).

# The scene layer has no GL dependency: the fuzz build (tests/fuzz) compiles it alone.
add_library(nusselt_scene STATIC
  io/atomic_file.cpp
  io/byte_cursor.cpp
  io/crc32.cpp
  io/npy_writer.cpp
  scene/builtin_scenes.cpp
  scene/cluster_tree.cpp
  scene/flat_scene_files.cpp
  scene/flatten.cpp
  scene/material.cpp
  scene/mesh.cpp
  scene/mesh_format.cpp
  scene/param_set.cpp
  scene/point_table.cpp
  scene/procedural.cpp
  scene/scene.cpp
  scene/scene_json.cpp
  scene/sun.cpp
  scene/texture.cpp
  scene/transform.cpp)
target_include_directories(nusselt_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
find_package(meshoptimizer REQUIRED)
target_link_libraries(nusselt_scene PUBLIC glm::glm fmt::fmt
                                    PRIVATE meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json ZLIB::ZLIB)

if(NUSSELT_FUZZ)
  return()
endif()

# glad's generated loader, in debug-wrapper mode. -fexceptions lets a GlError thrown by the
# post-call hook unwind through the generated C wrappers (see gl/debug_output.h).
add_library(nusselt_glad STATIC gl/glad/src/gl.c)
target_include_directories(nusselt_glad PUBLIC gl/glad/include)
target_compile_options(nusselt_glad PRIVATE -fexceptions -w)
set_target_properties(nusselt_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(nusselt_gl STATIC
  gl/buffer.cpp
  gl/buffer_texture.cpp
  gl/context.cpp
  gl/debug_output.cpp
  gl/egl_context.cpp
  gl/glfw_context.cpp
  gl/gpu_timer.cpp
  gl/osmesa_context.cpp
  gl/renderer_kind.cpp
  gl/self_test.cpp
  gl/shader_program.cpp
  gl/shader_source.cpp)
target_include_directories(nusselt_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders
                                      PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(nusselt_gl PUBLIC NUSSELT_SHADER_DIR="${NUSSELT_SHADER_DIR}")
# libOSMesa is dlopen()ed, never linked: see gl/osmesa_context.cpp.
target_link_libraries(nusselt_gl PUBLIC nusselt_glad glm::glm fmt::fmt spdlog::spdlog
                                 PRIVATE OpenGL::EGL glfw ${CMAKE_DL_LIBS})

# The display: the vertex-lit HDR pass, see-through compositing, exposure and tone map.
add_library(nusselt_render STATIC render/display_lod.cpp render/display_pass.cpp render/read_pixels.cpp)
target_include_directories(nusselt_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nusselt_render PUBLIC nusselt_gl nusselt_scene)

# The game prototype: a session (scene, suns, player, scheduler, display) driven headless or in a
# GLFW window with a Dear ImGui overlay (Debian's libimgui, with its GLFW and OpenGL 3 backends).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(nusselt_game STATIC
  game/game_session.cpp
  game/headless_game.cpp
  game/player.cpp
  game/window_game.cpp)
target_include_directories(nusselt_game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nusselt_game PUBLIC nusselt_gi nusselt_render nusselt_reference
                                   PRIVATE PkgConfig::IMGUI glfw spdlog::spdlog ${CMAKE_DL_LIBS})

add_executable(nusselt
  cli/main.cpp
  cli/option_checks.cpp
  cli/game_command.cpp
  cli/import_command.cpp
  cli/info_command.cpp
  cli/irradiance_command.cpp
  cli/reference_command.cpp
  cli/scene_command.cpp
  cli/selftest_command.cpp
  cli/shader_command.cpp
  cli/trace_command.cpp)
target_link_libraries(nusselt PRIVATE nusselt_gl nusselt_scene nusselt_content nusselt_gi nusselt_reference nusselt_game
                              CLI11::CLI11)
