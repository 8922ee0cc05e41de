# FE model tests: the element kinematics and failure rule (gtest, no deal.II) and the
# verification scenes at a small size (python checks running build/bin/ringfrag-fem, some on
# 2 MPI ranks).
add_executable(ringfrag-fem-tests test_hexahedron.cpp test_erosion.cpp test_fragments.cpp)
target_link_libraries(ringfrag-fem-tests PRIVATE ringfrag_hexahedron GTest::gtest_main)
gtest_discover_tests(ringfrag-fem-tests DISCOVERY_TIMEOUT 60)
# The explicit model itself (deal.II, one MPI rank) on a few elements: the energy balance.
add_executable(ringfrag-fem-model-tests test_energy_balance.cpp)
target_link_libraries(ringfrag-fem-model-tests PRIVATE ringfrag_fem GTest::gtest)
gtest_discover_tests(ringfrag-fem-model-tests TEST_PREFIX "fem." DISCOVERY_TIMEOUT 60)

function(ringfrag_fem_check name script)
  add_test(NAME fem.${name}
           COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   $<TARGET_FILE:ringfrag-fem> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(fem.${name} PROPERTIES TIMEOUT 900)
endfunction()

# docs/fem.md: what each check compares, the measured numbers and wall times.
ringfrag_fem_check(lame check_lame.py)
ringfrag_fem_check(plastic_collapse check_plastic_collapse.py)
ringfrag_fem_check(expanding_tube check_expanding_tube.py)
ringfrag_fem_check(ranks check_ranks.py)
ringfrag_fem_check(taylor_bar check_taylor_bar.py)
ringfrag_fem_check(bore_table check_bore_table.py)
ringfrag_fem_check(end_loading check_end_loading.py)
ringfrag_fem_check(tracers_lame check_tracers_lame.py)
ringfrag_fem_check(mesh_convergence check_mesh_convergence.py)
# The one-point element (uniform strain, viscous hourglass control) on the same references.
ringfrag_fem_check(lame_one_point check_lame.py --set "fem/integration=one point")
ringfrag_fem_check(taylor_bar_one_point check_taylor_bar.py --set "fem/integration=one point")
# Checkpoint and restart on 1 and 2 ranks (docs/checkpoint.md).
ringfrag_fem_check(restart_1_rank check_restart.py 1)
ringfrag_fem_check(restart_2_ranks check_restart.py 2)

# Bad input stops with a message naming the entry.
add_test(NAME cli.fem_rejects_the_explosive_scene
         COMMAND ringfrag-fem ${PROJECT_SOURCE_DIR}/cases/ring_1x1.prm -o ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(cli.fem_rejects_the_explosive_scene PROPERTIES
  PASS_REGULAR_EXPRESSION "scene 'ring' models the explosive charge.*ring_\\*_pressure.prm")
# cli.NAME: the 1:1 pressure ring with --set ASSIGNMENT stops with a message matching MESSAGE.
function(ringfrag_fem_rejects name assignment message)
  add_test(NAME cli.${name}
           COMMAND ringfrag-fem ${PROJECT_SOURCE_DIR}/cases/ring_1x1_pressure.prm
                   --set "${assignment}" -o ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
endfunction()
ringfrag_fem_rejects(fem_rejects_out_of_range_safety_factor "fem/safety factor=3"
  "'fem/safety factor' = 3 is out of range; allowed: \\[0.01, 1\\]")
ringfrag_fem_rejects(fem_rejects_out_of_range_erosion_failed_points "fem/erosion failed points=9"
  "'fem/erosion failed points' = 9 is out of range; allowed: \\[1, 8\\]")
ringfrag_fem_rejects(fem_rejects_fractional_erosion_failed_points "fem/erosion failed points=2.5"
  "'fem/erosion failed points' must be an integer, got 2.5")
add_test(NAME cli.fem_rejects_unknown_option
         COMMAND ringfrag-fem ${PROJECT_SOURCE_DIR}/cases/ring_1x1_pressure.prm --dx 1e-3)
set_tests_properties(cli.fem_rejects_unknown_option PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown option '--dx'")
