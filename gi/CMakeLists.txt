# gi/: the host side of the GI kernel: compiling and dispatching the hemisphere view kernel
# (hemisphere_kernel) and the bounce iteration over a flattened scene (irradiance_solver).
add_library(nusselt_gi STATIC
  hemisphere_kernel.cpp
  irradiance_solver.cpp)
target_include_directories(nusselt_gi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nusselt_gi PUBLIC nusselt_gl nusselt_scene)
