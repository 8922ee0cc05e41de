# Verification scenes at a small size. Each check runs build/bin/ringfrag-sph on cases/NAME.prm
# (with --set/--dx overrides to keep it small) and compares with an independent value.
function(ringfrag_sph_check name script)
  add_test(NAME sph.${name}
           COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   $<TARGET_FILE:ringfrag-sph> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(sph.${name} PROPERTIES TIMEOUT 600)
endfunction()

# docs/sph_verification.md: what each check compares, the measured numbers and wall times.
ringfrag_sph_check(sod check_sod.py)
ringfrag_sph_check(plate_impact check_plate_impact.py)
ringfrag_sph_check(detonation check_detonation.py)
# The detonation checks with the solver's default variable smoothing length (the ring runs'
# numerics); the plain one runs them with a fixed h.
ringfrag_sph_check(detonation_variable_h check_detonation.py --variable-h)
ringfrag_sph_check(gurney check_gurney.py)
# Total energy conserved to round-off by the compatible energy equation (1 and 2 ranks).
ringfrag_sph_check(energy_conservation check_energy_conservation.py)
set_tests_properties(sph.energy_conservation PROPERTIES PROCESSORS 2)
ringfrag_sph_check(thread_independence check_thread_independence.py)
ringfrag_sph_check(ring_without_damage check_ring_without_damage.py)
# Radial equilibrium of the ring wall: no layer-to-layer stress mode (docs/sph.md "Density diffusion").
ringfrag_sph_check(wall_equilibrium check_wall_equilibrium.py)
ringfrag_sph_check(oscillating_plate check_oscillating_plate.py)
ringfrag_sph_check(taylor_bar check_taylor_bar.py)
ringfrag_sph_check(ring_pressure check_ring_pressure.py)
ringfrag_sph_check(ring_pressure_table check_ring_pressure_table.py)
# The recorded ring load in both solvers (Newton on a rigid translation; the replay of a recording).
ringfrag_sph_check(recorded_load check_recorded_load.py $<TARGET_FILE:ringfrag-fem>)
# Checkpoint and restart (docs/checkpoint.md): killed and restarted runs against uninterrupted ones.
ringfrag_sph_check(restart check_restart.py)
# Runs with --threads 2 (and the fragmented ring of check_thread_independence.py): two cores.
set_tests_properties(sph.thread_independence PROPERTIES PROCESSORS 2)
