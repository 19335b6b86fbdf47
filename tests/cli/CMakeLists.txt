# Unix manners of every program: exit statuses, --version, the domain from the environment (README, "Exit
# statuses"). ~6 s; one daemon on a feature-test domain (160..229).
add_test(NAME cli.exit_statuses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_statuses.sh ${PROJECT_VERSION} $<TARGET_FILE:contimo>
                 $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-load> $<TARGET_FILE:contimo-pick-and-place>
                 $<TARGET_FILE:contimo-ipopt-worker> $<$<TARGET_EXISTS:contimo-gateway>:$<TARGET_FILE:contimo-gateway>>)
set_tests_properties(cli.exit_statuses PROPERTIES LABELS "cli;service" TIMEOUT 60
                     ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
# "-" for standard input, the progress bar on a terminal only, CONTIMO_PROFILE (tests/cli/unix_input.sh). ~3 s.
add_test(NAME cli.unix_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unix_input.sh $<TARGET_FILE:contimo> $<TARGET_FILE:contimo-pick-and-place>
                 $<TARGET_FILE:contimod> ${CMAKE_CURRENT_BINARY_DIR}/unix_input)
set_tests_properties(cli.unix_input PROPERTIES LABELS "cli;service" TIMEOUT 60
                     ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
