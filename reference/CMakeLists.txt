# reference/: the CPU reference renderer on Embree (DESIGN-NOTES section 6), and its progressive
# view (a GLFW window through engine/gl). Embree's and TBB's
# headers stay in this directory's .cpp files; the headers here expose only glm and scene types.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(nusselt_reference STATIC
  emitter_sampler.cpp
  image.cpp
  incoming_radiance.cpp
  irradiance_reference.cpp
  progressive_view.cpp
  ray_scene.cpp
  texture_sampler.cpp
  whitted_tracer.cpp)
target_include_directories(nusselt_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nusselt_reference PUBLIC nusselt_scene PRIVATE nusselt_gl glfw embree TBB::tbb PkgConfig::STB)
