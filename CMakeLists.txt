# Nusselt: unified dynamic global illumination — top-level build.
# One program (build/bin/nusselt) plus its tests. Heavy dependencies (OpenVDB, Embree) stay
# inside the single .cpp files that need them, so a change elsewhere never recompiles them.
cmake_minimum_required(VERSION 3.25)
project(nusselt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(NUSSELT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(NUSSELT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

# The fuzz build: clang with libFuzzer, ASan and UBSan, only the GL-free scene layer, the mesh
# file readers and the fuzz targets of tests/fuzz (scripts/test configures it in build-fuzz/).
option(NUSSELT_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

# The shader tree the engine loads at run time (overridable with NUSSELT_SHADERS / --shaders).
set(NUSSELT_SHADER_DIR ${CMAKE_SOURCE_DIR}/shaders)

find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
if(NUSSELT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  find_package(OpenMesh REQUIRED)
  find_package(TinyGLTF REQUIRED)
  add_subdirectory(engine)
  add_subdirectory(content)  # only its file readers in this build
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)

add_subdirectory(engine)
add_subdirectory(content)
add_subdirectory(gi)
add_subdirectory(reference)
add_subdirectory(apps)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
