# Shards of a study on real engines (docs/study.md): GNU parallel, and a Slurm
# job array on a single-node cluster the test starts (root only). Exit code
# 77 skips a test whose engine is not there.
add_test(NAME distributed.shards_run_by_gnu_parallel_merge_into_the_unsharded_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shards_with_gnu_parallel.sh $<TARGET_FILE:whiskerbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/parallel)
add_test(NAME distributed.shards_run_as_a_slurm_job_array_merge_into_the_unsharded_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shards_on_slurm.sh $<TARGET_FILE:whiskerbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(distributed.shards_run_by_gnu_parallel_merge_into_the_unsharded_study
                     distributed.shards_run_as_a_slurm_job_array_merge_into_the_unsharded_study
                     PROPERTIES LABELS distributed SKIP_RETURN_CODE 77 COST 500)
# Both start slurmctld/slurmd or many processes: one at a time.
set_tests_properties(distributed.shards_run_as_a_slurm_job_array_merge_into_the_unsharded_study
                     PROPERTIES RUN_SERIAL TRUE)
