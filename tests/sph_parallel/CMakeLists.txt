# Distributed SPH (issue 6): the same answers on 1 and 2 MPI ranks (check_ranks.py).
foreach(scene ring bonds sod)
  add_test(NAME sph_parallel.ranks_${scene}
           COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ranks.py
                   $<TARGET_FILE:ringfrag-sph> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR} ${scene})
  set_tests_properties(sph_parallel.ranks_${scene} PROPERTIES TIMEOUT 300 PROCESSORS 2)
endforeach()

# Checkpoint and restart on 2 ranks (docs/checkpoint.md): killed and restarted runs against the
# uninterrupted 2-rank run, byte for byte; the 2-rank checkpoint refused on 1 rank.
add_test(NAME sph_parallel.restart_2_ranks
         COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py
                 $<TARGET_FILE:ringfrag-sph> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(sph_parallel.restart_2_ranks PROPERTIES TIMEOUT 300 PROCESSORS 2)
