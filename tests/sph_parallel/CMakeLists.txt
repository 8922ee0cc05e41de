# Distributed SPH (issue 6): the same answers on 1 and 2 MPI ranks (check_ranks.py).
foreach(scene ring bonds slurm sod)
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

# Checkpoints written in parallel (docs/checkpoint.md, "Write path"), on 2 ranks: the parallel
# writer's file is the serial writer's byte for byte; pieces and a section past 4 GiB of a
# sparse file (64-bit offsets, without the memory or the disk); a failure on one rank raised on
# both (test_checkpoint_io.cpp).
find_package(MPI QUIET COMPONENTS CXX)
add_executable(ringfrag-checkpoint-io-tests test_checkpoint_io.cpp)
target_link_libraries(ringfrag-checkpoint-io-tests PRIVATE ringfrag_sph GTest::gtest)
add_test(NAME sph_parallel.checkpoint_io_2_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 2
                 $<TARGET_FILE:ringfrag-checkpoint-io-tests> ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_io)
set_tests_properties(sph_parallel.checkpoint_io_2_ranks PROPERTIES TIMEOUT 120 PROCESSORS 2)

# A 2-rank run checkpointed in calls of 4,096 bytes (RINGFRAG_CHECKPOINT_CHUNK_BYTES, the test
# hook of the chunk limit) and restarted from its last two checkpoints: the outputs byte for byte
# the uninterrupted run's; the files' sections against their header checksums, computed here.
add_test(NAME sph_parallel.checkpoint_chunked_restart
         COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_chunked_restart.py
                 $<TARGET_FILE:ringfrag-sph> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/chunked_restart)
set_tests_properties(sph_parallel.checkpoint_chunked_restart PROPERTIES TIMEOUT 300 PROCESSORS 2)
