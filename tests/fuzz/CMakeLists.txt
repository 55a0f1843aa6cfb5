# tests/fuzz: libFuzzer targets for every reader of untrusted bytes (scene JSON, the three files
# of a mesh set, and the mesh file importers), built with clang, ASan and UBSan (NUSSELT_FUZZ=ON, see the top-level
# CMakeLists). ctest runs each briefly on a seed corpus that make_fuzz_seeds writes from the
# current formats; a crash or sanitizer report fails the test.
set(NUSSELT_FUZZ_SECONDS 15 CACHE STRING "How long ctest runs each fuzz target")

add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE nusselt_scene)

add_executable(fuzz_scene_json fuzz_scene_json.cpp)
target_link_libraries(fuzz_scene_json PRIVATE nusselt_scene)
target_link_options(fuzz_scene_json PRIVATE -fsanitize=fuzzer)
set(fuzz_targets scene_json)
foreach(file IN ITEMS meta points lod)
  list(LENGTH fuzz_targets index)
  math(EXPR index "${index} - 1")
  add_executable(fuzz_mesh_${file} fuzz_mesh_files.cpp)
  target_compile_definitions(fuzz_mesh_${file} PRIVATE NUSSELT_FUZZ_FILE=${index})
  target_link_libraries(fuzz_mesh_${file} PRIVATE nusselt_scene)
  target_link_options(fuzz_mesh_${file} PRIVATE -fsanitize=fuzzer)
  list(APPEND fuzz_targets mesh_${file})
endforeach()

add_executable(fuzz_mesh_import fuzz_mesh_import.cpp)
target_link_libraries(fuzz_mesh_import PRIVATE nusselt_content_import)
target_link_options(fuzz_mesh_import PRIVATE -fsanitize=fuzzer)
list(APPEND fuzz_targets mesh_import)

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz.make_seeds COMMAND make_fuzz_seeds ${seeds})
set_tests_properties(fuzz.make_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
foreach(target IN LISTS fuzz_targets)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz.${target}
           COMMAND fuzz_${target} -max_total_time=${NUSSELT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${target}-
                   ${corpus} ${seeds}/${target})
  set_tests_properties(fuzz.${target} PROPERTIES FIXTURES_REQUIRED fuzz_seeds
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endforeach()
