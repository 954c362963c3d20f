# Sweeps: the plan (Catch2), and aquasim sweep/report end to end (scripts run
# against the real aquasim: locally, through GNU parallel, through a one-node
# Slurm cluster started by the test). Exit 77 is a skip, with its reason.
if(NOT TARGET gdl_experiments)
  return()
endif()
gdl_add_test(NAME sweep_spec_test SOURCES sweep_spec_test.cpp LIBS gdl_experiments LABELS sim sweep)

if(TARGET aquasim)
  foreach(_script spec_errors resume failing_run emit_jobs report physics_report slurm)
    add_test(NAME sweep_${_script}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${_script}.sh $<TARGET_FILE:aquasim>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    gdl_test_timeout(sweep_${_script} 300 LABELS sim sweep)
    set_tests_properties(sweep_${_script} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  # The cluster's start (up to 60 s for its node) and its jobs (up to 600 s,
  # slurm.sh's own limit, which says what was left) within the timeout.
  gdl_test_timeout(sweep_slurm 900)
  # One Slurm cluster on the machine at a time (ports and daemons of its own,
  # but CPUs shared); the other sweep tests may run beside it.
  set_tests_properties(sweep_slurm PROPERTIES RESOURCE_LOCK slurm_cluster)
endif()
