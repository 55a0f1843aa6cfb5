# gi/: the host side of the GI kernel: the scene's tables on the GPU (gpu_scene), compiling and
# dispatching the hemisphere view kernel (hemisphere_kernel), the bounce iteration over a flattened
# scene (irradiance_solver, with radiance_refinement and two_sided_pass), and the game's per-frame
# update scheduler (update_scheduler, with lighting_lod and change_regions).
add_library(nusselt_gi STATIC
  change_regions.cpp
  gpu_scene.cpp
  hemisphere_kernel.cpp
  irradiance_solver.cpp
  lighting_lod.cpp
  radiance_refinement.cpp
  sun_light_pass.cpp
  two_sided_pass.cpp
  update_scheduler.cpp)
target_link_libraries(nusselt_gi PUBLIC nusselt_gl nusselt_scene)
