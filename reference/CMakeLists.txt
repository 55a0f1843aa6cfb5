# reference/: the CPU reference renderer (docs/reference.md): Monte Carlo irradiance per point
# and a Whitted-style tracer for images, both over engine/raycast's Embree scene. TBB's headers
# stay in this directory's .cpp files; the headers expose only glm and scene types.
find_package(TBB REQUIRED)
add_library(nusselt_reference STATIC
  emitter_sampler.cpp
  incoming_radiance.cpp
  irradiance_reference.cpp
  texture_sampler.cpp
  whitted_tracer.cpp)
target_link_libraries(nusselt_reference PUBLIC nusselt_raycast nusselt_scene nusselt_io PRIVATE TBB::tbb)
