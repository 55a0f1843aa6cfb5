# engine/: the foundation every other layer stands on. From the bottom: file I/O (io/), the scene
# model and its formats (scene/), GL contexts and plumbing (gl/), the display (render/) and the
# ray-cast scene on Embree (raycast/). Nothing here includes gi/, content/, reference/ or apps/
# (tests/python/test_layers.py checks it). Every target's include root is the repository root:
# a path in an #include names the file from there.

# File I/O: atomic writes, bounds-checked bytes, CRC-32, .npy tables and images (stb).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(nusselt_io STATIC
  io/atomic_file.cpp
  io/byte_cursor.cpp
  io/crc32.cpp
  io/image.cpp
  io/npy_writer.cpp)
target_include_directories(nusselt_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nusselt_io PUBLIC glm::glm fmt::fmt PRIVATE ZLIB::ZLIB PkgConfig::STB)

# Level of detail as one concept (docs/lod.md): the level types, the error-to-distance rule and
# the measured error, the invariants, and linking by parent. The content tool, the generators,
# the flattener and the kernel's host side all take their rules from here.
add_library(nusselt_lod STATIC lod/closest_point.cpp lod/invariants.cpp lod/linking.cpp lod/refinement.cpp)
target_link_libraries(nusselt_lod PUBLIC nusselt_io glm::glm PRIVATE fmt::fmt)

# The scene layer has no GL dependency: the fuzz build (tests/fuzz) compiles it alone.
add_library(nusselt_scene STATIC
  scene/builtin_scenes.cpp
  scene/cluster_tree.cpp
  scene/flat_scene_files.cpp
  scene/flatten.cpp
  scene/generators/foliage.cpp
  scene/generators/shapes.cpp
  scene/generators/terrain.cpp
  scene/material.cpp
  scene/mesh.cpp
  scene/mesh_format.cpp
  scene/param_set.cpp
  scene/point_table.cpp
  scene/procedural.cpp
  scene/scene.cpp
  scene/scene_json.cpp
  scene/strict_json.cpp
  scene/sun.cpp
  scene/sun_table.cpp
  scene/texture.cpp
  scene/transform.cpp
  scene/walk_roots.cpp)
find_package(meshoptimizer REQUIRED)
target_link_libraries(nusselt_scene PUBLIC nusselt_lod nusselt_io glm::glm fmt::fmt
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
target_include_directories(nusselt_gl PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(nusselt_gl PUBLIC NUSSELT_SHADER_DIR="${NUSSELT_SHADER_DIR}")
# libOSMesa is dlopen()ed, never linked: see gl/osmesa_context.cpp.
target_link_libraries(nusselt_gl PUBLIC nusselt_glad glm::glm fmt::fmt spdlog::spdlog
                                 PRIVATE OpenGL::EGL glfw ${CMAKE_DL_LIBS})

# The display: the vertex-lit HDR pass, see-through compositing, exposure and tone map.
add_library(nusselt_render STATIC render/display_lod.cpp render/display_pass.cpp render/exposure.cpp
                           render/read_pixels.cpp)
target_link_libraries(nusselt_render PUBLIC nusselt_gl nusselt_scene)

# The ray-cast scene: Embree's BVH over a flattened scene, for the CPU reference and the game's
# ground following. Embree's headers stay in raycast/ray_scene.cpp.
find_package(embree 3 REQUIRED)
add_library(nusselt_raycast STATIC raycast/ray_scene.cpp)
target_link_libraries(nusselt_raycast PUBLIC nusselt_scene PRIVATE embree)
