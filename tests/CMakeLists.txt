# Test suite: GoogleTest executables registered with ctest under labels
#   unit        fast checks of single pieces (foamTools' C++ included)
#   validation  physics against analytic solutions at test resolution (CPU backend)
#   gpu         the same validation on the CUDA backend (needs a GPU; excluded in CI)
#   endtoend    the porosph executable and its outputs read by meshio and VTK
#   foam        foamTools against OpenFOAM's own tools (Debian's openfoam package, see tests/foam/)
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  # The GPU machine has no Debian googletest package: use a source tree carried along.
  set(POROSPH_GTEST_SOURCE "/usr/src/googletest" CACHE PATH "GoogleTest source tree used when no package is found")
  if(NOT EXISTS ${POROSPH_GTEST_SOURCE}/CMakeLists.txt)
    message(FATAL_ERROR "GoogleTest not found: install libgtest-dev or set POROSPH_GTEST_SOURCE")
  endif()
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${POROSPH_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  add_library(GTest::gtest_main ALIAS gtest_main)
endif()

add_library(porosph_test_support STATIC support/test_support.cpp support/fixed_steps.cpp)
target_include_directories(porosph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porosph_test_support PUBLIC porosph_core GTest::gtest_main PRIVATE porosph_warnings)
target_compile_definitions(porosph_test_support PRIVATE POROSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(unit_tests
  unit/test_kernel.cpp
  unit/test_eos.cpp
  unit/test_neighbours.cpp
  unit/test_case_reader.cpp
  unit/test_vtu.cpp
  unit/test_operators.cpp
  unit/test_transport_terms.cpp
  unit/test_species_reader.cpp)
target_link_libraries(unit_tests PRIVATE porosph_test_support porosph_warnings)
add_test(NAME unit COMMAND unit_tests)
set_tests_properties(unit PROPERTIES LABELS unit)

# foamTools' C++ (sphToFoam's pieces), without OpenFOAM: meshes are written by the tests themselves.
add_executable(foam_unit_tests
  support/block_poly_mesh.cpp
  unit/test_foam_mesh.cpp
  unit/test_foam_shepard.cpp
  unit/test_sph_to_foam.cpp)
target_link_libraries(foam_unit_tests PRIVATE porosph_test_support porosph_foam porosph_warnings)
add_test(NAME foam_unit COMMAND foam_unit_tests)
set_tests_properties(foam_unit PROPERTIES LABELS unit)

add_executable(validation_tests
  validation/test_rest_box.cpp
  validation/test_still_water.cpp
  validation/test_channel_flows.cpp
  validation/test_backend_agreement.cpp
  validation/test_term_sets.cpp
  validation/test_pressure_lane.cpp
  validation/test_transport.cpp
  validation/test_skin.cpp
  validation/test_seed_resolution_gpu.cpp)
target_link_libraries(validation_tests PRIVATE porosph_test_support porosph_warnings)
add_test(NAME validation COMMAND validation_tests --gtest_filter=*/cpu*:BackendAgreement.CpuFloat*:TermSetOf.*)  # cpu, cpufloat
set_tests_properties(validation PROPERTIES LABELS validation TIMEOUT 900)
add_test(NAME gpu_validation COMMAND validation_tests --gtest_filter=*/cuda*:BackendAgreement.Cuda*:SeedResolutionGpu.*)
set_tests_properties(gpu_validation PROPERTIES LABELS gpu TIMEOUT 900)

# The GPU's batched neighbour loop on the host, its warps emulated: an executable of its own, since its
# PoroSPH headers are compiled as device code (support/emulated_warp.hpp) and must not meet the host
# definitions of other test files. emulated_warp_chunked: the same with the candidates tested in chunks
# (POROSPH_SWEEP_CHUNKED, a variant being timed).
foreach(chunked 0 1)
  set(name emulated_warp)
  if(chunked)
    string(APPEND name _chunked)
  endif()
  add_executable(${name}_tests unit/test_batched_neighbours_warp.cpp)
  target_link_libraries(${name}_tests PRIVATE GTest::gtest_main porosph_warnings)
  target_include_directories(${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/solver)
  target_compile_definitions(${name}_tests PRIVATE POROSPH_SWEEP_CHUNKED=${chunked})
  add_test(NAME ${name} COMMAND ${name}_tests)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endforeach()

# The GPU's own pieces against brute force (needs a GPU to run; built wherever nvcc is).
if(POROSPH_HAVE_CUDA)
  add_executable(gpu_unit_tests unit/test_batched_neighbours.cu unit/test_cuda_sort.cu)
  set_target_properties(gpu_unit_tests PROPERTIES CUDA_STANDARD 20 CUDA_STANDARD_REQUIRED ON)
  target_compile_options(gpu_unit_tests PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math>)
  target_link_libraries(gpu_unit_tests PRIVATE porosph_test_support porosph_warnings)
  add_test(NAME gpu_unit COMMAND gpu_unit_tests)
  set_tests_properties(gpu_unit PROPERTIES LABELS gpu TIMEOUT 600)
endif()

# Multiphase (pairwise forces, shifting, adaptive h, density ratios): its own executable, labels
# validation (cpu, cpufloat) and gpu (cuda).
add_executable(multiphase_tests
  multiphase/multiphase_support.cpp
  multiphase/test_two_layer.cpp
  multiphase/test_laplace.cpp
  multiphase/test_static_interface.cpp
  multiphase/test_hysing.cpp
  multiphase/test_adaptive_h.cpp)
target_link_libraries(multiphase_tests PRIVATE porosph_test_support porosph_warnings)
add_test(NAME multiphase COMMAND multiphase_tests --gtest_filter=*/cpu*:-*/cuda)
set_tests_properties(multiphase PROPERTIES LABELS validation TIMEOUT 900)
add_test(NAME gpu_multiphase COMMAND multiphase_tests --gtest_filter=*/cuda)
set_tests_properties(gpu_multiphase PROPERTIES LABELS gpu TIMEOUT 900)
add_executable(multiphase_unit_tests multiphase/test_units.cpp)
target_link_libraries(multiphase_unit_tests PRIVATE porosph_test_support porosph_warnings)
add_test(NAME multiphase_unit COMMAND multiphase_unit_tests)
set_tests_properties(multiphase_unit PROPERTIES LABELS unit)

# End to end: the executable, exit codes, and outputs opened by meshio and VTK (Debian's python3).
set(POROSPH_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with meshio, vtk, numpy (Debian's)")
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/cli.sh $<TARGET_FILE:porosph>)
add_test(NAME outputs_readable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/outputs.sh $<TARGET_FILE:porosph>
                                       ${POROSPH_SYSTEM_PYTHON})
add_test(NAME species_outputs_readable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/species_outputs.sh
                                               $<TARGET_FILE:porosph> ${POROSPH_SYSTEM_PYTHON})
add_test(NAME restart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/restart.sh $<TARGET_FILE:porosph>)
add_test(NAME blowup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/blowup.sh $<TARGET_FILE:porosph>
                                ${POROSPH_SYSTEM_PYTHON})
add_test(NAME disk_full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/endtoend/diskfull.sh $<TARGET_FILE:porosph>)
set_tests_properties(disk_full PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(cli outputs_readable species_outputs_readable restart blowup disk_full PROPERTIES LABELS endtoend)

# Meshing (porosph-mesh, meshing/tests): only where gmsh's C++ API was found.
if(TARGET porosph_meshing)
  add_subdirectory(${PROJECT_SOURCE_DIR}/meshing/tests ${CMAKE_BINARY_DIR}/meshing/tests)
endif()
# foamTools against OpenFOAM's own tools (Debian's openfoam and gmsh; a test exits 77, reported as
# skipped, where they are not installed).
add_test(NAME foam_geo_to_foam COMMAND ${POROSPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/geo_to_foam.py)
add_test(NAME foam_sph_to_foam COMMAND ${POROSPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/sph_to_foam_openfoam.py
                                       $<TARGET_FILE:sphToFoam>)
add_test(NAME foam_permeability COMMAND ${POROSPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/permeability.py
                                        $<TARGET_FILE:porosph> $<TARGET_FILE:sphToFoam>)
add_test(NAME foam_transport COMMAND ${POROSPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foam/transport.py
                                      $<TARGET_FILE:porosph> $<TARGET_FILE:sphToFoam>)
set_tests_properties(foam_geo_to_foam foam_sph_to_foam foam_permeability foam_transport PROPERTIES LABELS foam
                                                                                   SKIP_RETURN_CODE 77 TIMEOUT 600)

add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/style/format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# No OMP_WAIT_POLICY here: on a quiet machine (CI) passive waiting made the multiphase two-layer test 5x
# slower (76 s against 15 s) and the validation test 3x; spinning only hurts on a machine shared with
# other jobs (README.md, "The two backends").
