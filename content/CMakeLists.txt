# content/: getting content in. The importer reads triangle mesh files (tinyobjloader for OBJ +
# MTL; OpenMesh for PLY, STL and OFF; tinygltf for glTF 2.0) into Nusselt meshes; lod/ builds their
# LOD hierarchy (OpenVDB remeshing, meshoptimizer simplification, nanoflann k-d trees);
# scene_loader resolves a command's SCENE argument. Every library's headers stay inside the one
# .cpp that uses it; OpenVDB's (the heaviest) only in lod/vdb_remesh.cpp.
find_package(tinyobjloader REQUIRED)

# The file readers alone: what the fuzz build (NUSSELT_FUZZ) compiles and fuzzes.
add_library(nusselt_content_import STATIC
  import/gltf_reader.cpp
  import/mesh_import.cpp
  import/obj_reader.cpp
  import/openmesh_reader.cpp)
target_link_libraries(nusselt_content_import PUBLIC nusselt_scene
                      PRIVATE OpenMeshCore TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)
# GCC 12 warns about OpenMesh's own property containers when they are instantiated here.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(import/openmesh_reader.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
if(NUSSELT_FUZZ)
  return()
endif()

# Debian's FindOpenVDB.cmake insists on Boost.Iostreams, which the headers used here do not need:
# link the library directly.
find_library(OPENVDB_LIBRARY NAMES openvdb REQUIRED)
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
add_library(nusselt_content STATIC
  lod/level_cleaning.cpp
  lod/level_error.cpp
  lod/lod_builder.cpp
  lod/lod_check.cpp
  lod/mesh_merge.cpp
  lod/parent_links.cpp
  lod/point_index.cpp
  lod/simplify.cpp
  lod/vdb_remesh.cpp
  scene_loader.cpp)
target_include_directories(nusselt_content PRIVATE ${OPENVDB_INCLUDE_DIR})
target_link_libraries(nusselt_content PUBLIC nusselt_content_import nusselt_scene
                      PRIVATE ${OPENVDB_LIBRARY} meshoptimizer::meshoptimizer nanoflann::nanoflann TBB::tbb spdlog::spdlog)
