# apps/: the applications, on top of every other layer. game/ is the game prototype, viewer/ the
# reference tracer's progressive window, cli/ the nusselt program whose commands run them all.

# The game prototype: a session (scene, suns, player, scheduler, display) driven headless or in a
# GLFW window with a Dear ImGui overlay (Debian's libimgui, with its GLFW and OpenGL 3 backends).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(nusselt_game STATIC
  game/game_session.cpp
  game/headless_game.cpp
  game/player.cpp
  game/window_game.cpp)
target_link_libraries(nusselt_game PUBLIC nusselt_gi nusselt_render nusselt_raycast nusselt_io
                                   PRIVATE PkgConfig::IMGUI glfw spdlog::spdlog ${CMAKE_DL_LIBS})

# The tracer's interactive view: a GLFW window through engine/gl streaming reference/'s image.
add_library(nusselt_viewer STATIC viewer/progressive_view.cpp)
target_link_libraries(nusselt_viewer PUBLIC nusselt_reference nusselt_io PRIVATE nusselt_gl glfw)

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
target_link_libraries(nusselt PRIVATE nusselt_gl nusselt_scene nusselt_content nusselt_gi nusselt_reference
                              nusselt_game nusselt_viewer CLI11::CLI11)
