# meshing: .geo porous rocks -> SPH particle files (gmsh C++ API), and the porous-rock generators.
# Built only where gmsh's C++ API is installed (Debian: libgmsh-dev); the rest of PoroSPH builds without.
if(NOT POROSPH_ENABLE_GMSH)
  message(STATUS "PoroSPH: POROSPH_ENABLE_GMSH is off: porosph-mesh is not built")
  set(POROSPH_HAVE_GMSH OFF PARENT_SCOPE)
  return()
endif()
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(STATUS "PoroSPH: gmsh C++ API not found (install libgmsh-dev): porosph-mesh is not built")
  set(POROSPH_HAVE_GMSH OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "PoroSPH: gmsh ${GMSH_LIBRARY}: building porosph-mesh")
set(POROSPH_HAVE_GMSH ON PARENT_SCOPE)

add_library(gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION ${GMSH_LIBRARY}
                                            INTERFACE_INCLUDE_DIRECTORIES ${GMSH_INCLUDE_DIR})

# The generators only write text: no gmsh in them.
add_library(porosph_generators STATIC
  src/generators/grain_pack.cpp
  src/generators/grain_placement.cpp
  src/generators/grain_arrays.cpp
  src/generators/geo_writer.cpp)
target_include_directories(porosph_generators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(porosph_generators PRIVATE porosph_warnings)

add_library(porosph_meshing STATIC
  src/gmsh_session.cpp
  src/geo_loader.cpp
  src/cad_projector.cpp
  src/rasterize.cpp
  src/boundary_band.cpp
  src/particle_sampler.cpp
  src/geometry_checks.cpp
  src/staged_directory.cpp
  src/particle_files.cpp
  src/foam_msh.cpp
  src/mesh_report.cpp
  src/mesh_command.cpp)
target_include_directories(porosph_meshing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(porosph_meshing PUBLIC porosph_core porosph_generators gmsh::gmsh PRIVATE porosph_warnings)

add_executable(porosph-mesh app/main.cpp app/generate_commands.cpp)
target_link_libraries(porosph-mesh PRIVATE porosph_meshing CLI11::CLI11 porosph_warnings)
target_compile_definitions(porosph-mesh PRIVATE POROSPH_VERSION="${PROJECT_VERSION}")
install(TARGETS porosph-mesh)
