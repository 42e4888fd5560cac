# foamTools: OpenFOAM interoperability. sphToFoam is standalone C++ (Debian's OpenFOAM ships no headers);
# the drivers (geoToFoam, the cross-checks) are Python scripts next to this file. See README.md.
add_library(porosph_foam STATIC
  src/foam_reader.cpp
  src/poly_mesh.cpp
  src/mesh_geometry.cpp
  src/shepard.cpp
  src/foam_fields.cpp
  src/field_recipes.cpp
  src/staged_directory.cpp
  src/sph_frame.cpp
  src/sph_to_foam.cpp)
target_include_directories(porosph_foam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(porosph_foam PUBLIC porosph_core PRIVATE porosph_warnings)

add_executable(sphToFoam src/main.cpp)
target_link_libraries(sphToFoam PRIVATE porosph_foam CLI11::CLI11 porosph_warnings)
install(TARGETS sphToFoam)
