# Stability on hard cases (issue 5): the small versions of scripts/hard-cases.py; each fails when
# a case is not stable. docs/hard_cases.md.
# hard_cases.small: strong Sod, explosive-steel interface with expanding products, oscillating
# plate, FE ring eroding by distortion, a long 1D run (about 20-40 s).
if(TARGET ringfrag-fem)
  add_test(NAME hard_cases.small
           COMMAND ${RINGFRAG_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/hard-cases.py --small
                   --only sod,gurney,plate,fem_distorted,long
                   -o ${CMAKE_CURRENT_BINARY_DIR}/small
                   --sph $<TARGET_FILE:ringfrag-sph> --fem $<TARGET_FILE:ringfrag-fem>)
  set_tests_properties(hard_cases.small PROPERTIES TIMEOUT 300)
endif()
# hard_cases.small_noh_rings: the Noh implosion at dx = 0.02 and the colliding rubber rings at
# dx = 2 mm, with artificial stress (must hold) and without (run to show the tensile
# instability; it does not fail the test). About 20-25 s.
add_test(NAME hard_cases.small_noh_rings
         COMMAND ${RINGFRAG_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/hard-cases.py --small
                 --only noh,rubber_rings,rubber_rings_no_as
                 -o ${CMAKE_CURRENT_BINARY_DIR}/small_noh_rings
                 --sph $<TARGET_FILE:ringfrag-sph>)
set_tests_properties(hard_cases.small_noh_rings PROPERTIES TIMEOUT 300)
# hard_cases.noh: the Noh implosion at dx = 0.01, its post-shock density within 5 % of 16
# (issue 17; docs/sph.md "Noh: the density behind the shock"). About 30 s.
add_test(NAME hard_cases.noh
         COMMAND ${RINGFRAG_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/hard-cases.py --only noh
                 -o ${CMAKE_CURRENT_BINARY_DIR}/noh --sph $<TARGET_FILE:ringfrag-sph>)
set_tests_properties(hard_cases.noh PROPERTIES TIMEOUT 300)
