# reference/: the CPU reference renderer on Embree (DESIGN-NOTES section 6). Embree's and TBB's
# headers stay in this directory's .cpp files; the headers here expose only glm and scene types.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
add_library(nusselt_reference STATIC
  incoming_radiance.cpp
  irradiance_reference.cpp
  ray_scene.cpp)
target_include_directories(nusselt_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nusselt_reference PUBLIC nusselt_scene PRIVATE embree TBB::tbb)
