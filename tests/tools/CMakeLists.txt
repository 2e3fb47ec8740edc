# tools/slurm against a real single-node Slurm (Debian's slurm-wlm, installed by the test when
# missing and run as root); exit 77 (no packages, no root, daemons that cannot start) is a skip
# with its reason in the test's output.
add_test(NAME SlurmIntegration
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_integration_test.sh $<TARGET_FILE:invdrive>)
set_tests_properties(SlurmIntegration PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
