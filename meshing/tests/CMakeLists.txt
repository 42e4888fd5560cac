# Tests of porosph-mesh (added by tests/CMakeLists.txt when gmsh is there):
#   meshing_unit        generators, and every bad input through the command line (label unit)
#   meshing_validation  particles against exact geometry: porosity, support, normals (label validation)
add_executable(meshing_tests
  mesh_test_support.cpp
  test_generators.cpp
  test_mesh_geometry.cpp
  test_mesh_groups.cpp
  test_mesh_cli.cpp)
target_link_libraries(meshing_tests PRIVATE porosph_meshing porosph_test_support porosph_warnings)
target_compile_definitions(meshing_tests PRIVATE POROSPH_MESH_EXE="$<TARGET_FILE:porosph-mesh>")
add_dependencies(meshing_tests porosph-mesh)
add_test(NAME meshing_unit COMMAND meshing_tests --gtest_filter=Generators.*:MeshCli.*)
set_tests_properties(meshing_unit PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME meshing_validation COMMAND meshing_tests --gtest_filter=MeshGeo*.*)
set_tests_properties(meshing_validation PROPERTIES LABELS validation TIMEOUT 300)
