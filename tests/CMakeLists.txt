# tests/: GoogleTest suites (cpp/) run by ctest, plus command-level checks of the nusselt
# program, including a real GLFW window under Xvfb. The Python suite (python/) is run by
# scripts/test through pytest.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(nusselt_tests
  cpp/buffer_texture_test.cpp
  cpp/context_test.cpp
  cpp/self_test_test.cpp
  cpp/shader_program_test.cpp
  cpp/shader_source_test.cpp
  cpp/content/lod_builder_test.cpp
  cpp/game/player_test.cpp
  cpp/content/mesh_import_test.cpp
  cpp/gi/irradiance_solver_test.cpp
  cpp/gi/lod_selection_test.cpp
  cpp/gi/radiance_refinement_test.cpp
  cpp/gi/two_sided_test.cpp
  cpp/gi/regional_change_test.cpp
  cpp/gi/sun_light_test.cpp
  cpp/gi/two_suns_test.cpp
  cpp/gi/update_scheduler_test.cpp
  cpp/reference/reference_test.cpp
  cpp/render/display_lod_test.cpp
  cpp/render/display_pass_test.cpp
  cpp/render/exposure_test.cpp
  cpp/reference/whitted_tracer_test.cpp
  cpp/scene/builtin_scenes_test.cpp
  cpp/scene/cluster_tree_test.cpp
  cpp/scene/flatten_gpu_test.cpp
  cpp/scene/flatten_test.cpp
  cpp/scene/mesh_format_test.cpp
  cpp/scene/scene_json_test.cpp
  cpp/scene/walk_roots_test.cpp)
find_package(TBB REQUIRED)
target_link_libraries(nusselt_tests PRIVATE nusselt_gl nusselt_scene nusselt_content nusselt_gi nusselt_reference nusselt_render nusselt_raycast nusselt_io nusselt_game TBB::tbb ZLIB::ZLIB GTest::gtest_main GTest::gmock)
target_compile_definitions(nusselt_tests PRIVATE NUSSELT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(nusselt_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "NUSSELT_GL_DEBUG=1")

add_test(NAME cli.info_reports_egl_and_osmesa COMMAND nusselt info --require egl,osmesa)
add_test(NAME cli.selftest_egl COMMAND nusselt selftest --backend egl)
add_test(NAME cli.selftest_osmesa COMMAND nusselt selftest --backend osmesa)
# A real window on a virtual display: GLFW needs an X server, Xvfb provides one.
add_test(NAME window.glfw_context_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1280x720x24" $<TARGET_FILE:nusselt> info --require glfw --backend glfw)
add_test(NAME window.selftest_glfw_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1280x720x24" $<TARGET_FILE:nusselt> selftest --backend glfw)
# Every test runs with KHR_debug on: a GL error anywhere fails it.
set_tests_properties(cli.info_reports_egl_and_osmesa cli.selftest_egl cli.selftest_osmesa
                     window.glfw_context_under_xvfb window.selftest_glfw_under_xvfb
                     PROPERTIES ENVIRONMENT "NUSSELT_GL_DEBUG=1")
