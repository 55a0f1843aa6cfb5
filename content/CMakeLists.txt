# content/: getting content in. The importer reads triangle mesh files (OpenMesh for OBJ, PLY,
# STL and OFF; tinygltf for glTF 2.0) into Nusselt meshes; scene_loader resolves a command's
# SCENE argument. OpenMesh and tinygltf headers stay inside their one reader .cpp each.
add_library(nusselt_content STATIC
  import/gltf_reader.cpp
  import/mesh_import.cpp
  import/openmesh_reader.cpp
  scene_loader.cpp)
target_include_directories(nusselt_content PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nusselt_content PUBLIC nusselt_scene PRIVATE OpenMeshCore TinyGLTF::TinyGLTF spdlog::spdlog)
# GCC 12 warns about OpenMesh's own property containers when they are instantiated here.
set_source_files_properties(import/openmesh_reader.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
