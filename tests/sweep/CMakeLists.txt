# Sweeps: the plan (Catch2), and aquasim sweep/report end to end (scripts run
# against the real aquasim: locally, through GNU parallel, through a one-node
# Slurm cluster started by the test). Exit 77 is a skip, with its reason.
if(NOT TARGET gdl_experiments)
  return()
endif()
gdl_add_test(NAME sweep_spec_test SOURCES sweep_spec_test.cpp LIBS gdl_experiments LABELS sim sweep)

if(TARGET aquasim)
  foreach(_script spec_errors resume failing_run emit_jobs report slurm)
    add_test(NAME sweep_${_script}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${_script}.sh $<TARGET_FILE:aquasim>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(sweep_${_script} PROPERTIES
      TIMEOUT 300 LABELS "sim;sweep" SKIP_RETURN_CODE 77)
  endforeach()
  # One Slurm cluster on the machine at a time (ports and daemons of its own,
  # but CPUs shared); the other sweep tests may run beside it.
  set_tests_properties(sweep_slurm PROPERTIES RESOURCE_LOCK slurm_cluster)
endif()
