# The Slurm test: a single-node Slurm cluster started by the test itself (slurm_cluster.sh)
# runs a sweep as a job array. Exit code 77 (only where Slurm cannot start) counts as skipped.
add_test(NAME Slurm.SweepJobArray
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_sweep.sh $<TARGET_FILE:hzdhlip>
                 ${PROJECT_SOURCE_DIR}/data/sweeps/cluster_smoke.yaml)
set_tests_properties(Slurm.SweepJobArray PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
