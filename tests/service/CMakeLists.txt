# Service tests: the request path with a fake transport, and real processes over DDS on loopback.
# support/ holds their shared helpers, header-only, included as "support/...": the engine tests' RecordingSink,
# and for the e2e tests the child processes and contimod on a domain of the test's own (CONTIMOD_PATH); and
# asan_options.cpp, linked into every executable here that makes a DDS participant (CONTIMO_DDS_TEST_SOURCES).
set(CONTIMO_DDS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/asan_options.cpp)
add_executable(test_service_engine test_engine.cpp)
target_link_libraries(test_service_engine PRIVATE contimo_service_core GTest::gtest_main)
contimo_target_options(test_service_engine)
# TSan reads its suppressions (Fast DDS internals only, see tsan.supp) from here; other builds ignore it.
# Child processes (contimod, check clients) inherit the environment.
set(CONTIMO_SERVICE_TEST_ENV "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
gtest_discover_tests(test_service_engine DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# The fair admission queue of the lanes (header-only).
add_executable(test_service_fair_queue test_fair_queue.cpp)
target_link_libraries(test_service_fair_queue PRIVATE contimo_service_core GTest::gtest_main)
contimo_target_options(test_service_fair_queue)
gtest_discover_tests(test_service_fair_queue DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 30)

# The kinetostatic model over the service: wire round trip and validation, engine with a fake sink.
add_executable(test_service_kinetostatic test_kinetostatic_service.cpp)
target_link_libraries(test_service_kinetostatic PRIVATE contimo_service_core GTest::gmock GTest::gtest_main)
contimo_target_options(test_service_kinetostatic)
gtest_discover_tests(test_service_kinetostatic DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

add_executable(test_service_json_log test_json_log.cpp)
target_link_libraries(test_service_json_log PRIVATE contimo_daemon nlohmann_json::nlohmann_json GTest::gtest_main)
contimo_target_options(test_service_json_log)
gtest_discover_tests(test_service_json_log DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 30)

add_executable(contimo_check_client check_client.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(contimo_check_client PRIVATE contimo::client CLI11::CLI11)
contimo_target_options(contimo_check_client)

add_executable(test_service_e2e test_e2e.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_e2e PRIVATE contimo::client GTest::gtest_main)
target_compile_definitions(test_service_e2e PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                    CHECK_CLIENT_PATH="$<TARGET_FILE:contimo_check_client>")
add_dependencies(test_service_e2e contimod contimo_check_client)
contimo_target_options(test_service_e2e)
# Each test starts its own daemon on its own domain; RUN_SERIAL keeps the /dev/shm check meaningful.
# (DISCOVERY_TIMEOUT is an option of gtest_discover_tests: after PROPERTIES it swallowed ENVIRONMENT.)
gtest_discover_tests(test_service_e2e DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# Constrained IK through the Ipopt pool and workspace jobs, at the engine (no DDS). The reference answers need
# Ipopt in this test process (contimo::constrained, one solve at a time); the daemon never links it.
add_executable(test_service_engine_constrained test_engine_constrained.cpp)
target_link_libraries(test_service_engine_constrained PRIVATE contimo_service_core contimo::constrained GTest::gtest_main)
add_dependencies(test_service_engine_constrained contimo-ipopt-worker)
contimo_target_options(test_service_engine_constrained)
gtest_discover_tests(test_service_engine_constrained DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60
                     ENVIRONMENT "ASAN_OPTIONS=handle_segv=0")

# End to end with real processes: constrained IK from several client processes, fault injection through the
# daemon, workspace jobs over DDS and the CLI with and without --local.
add_executable(contimo_constrained_client constrained_client.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(contimo_constrained_client PRIVATE contimo::client contimo::constrained CLI11::CLI11)
contimo_target_options(contimo_constrained_client)
add_executable(test_service_e2e_constrained test_e2e_constrained.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_e2e_constrained PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_service_e2e_constrained PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CONSTRAINED_CLIENT_PATH="$<TARGET_FILE:contimo_constrained_client>"
                           CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>" LOAD_PATH="$<TARGET_FILE:contimo-load>")
add_dependencies(test_service_e2e_constrained contimod contimo_constrained_client contimo contimo-ipopt-worker
                 contimo-load)
contimo_target_options(test_service_e2e_constrained)
gtest_discover_tests(test_service_e2e_constrained DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 RUN_SERIAL TRUE
                     ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# plan: the engine with a recording sink, and Trajectory <-> Reply.plan.
add_executable(test_service_plan test_plan.cpp)
target_link_libraries(test_service_plan PRIVATE contimo_service_core GTest::gmock GTest::gtest_main)
contimo_target_options(test_service_plan)
gtest_discover_tests(test_service_plan DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# plan end to end: contimod, `contimo plan` and the pick-and-place scheduler as processes over loopback DDS.
add_executable(test_service_plan_e2e test_plan_e2e.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_plan_e2e PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_compile_definitions(test_service_plan_e2e PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CHECK_CLIENT_PATH="$<TARGET_FILE:contimo_check_client>"
                           CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>" PNP_PATH="$<TARGET_FILE:contimo-pick-and-place>"
                           PNP_JOBS="${PROJECT_SOURCE_DIR}/clients/pick_and_place/jobs.example.json"
                           CONTIMO_PROFILE_DIR="${CONTIMO_SOURCE_PROFILE_DIR}" CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
add_dependencies(test_service_plan_e2e contimod contimo_check_client contimo contimo-pick-and-place)
contimo_target_options(test_service_plan_e2e)
gtest_discover_tests(test_service_plan_e2e DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 120 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# The kinetostatic model end to end: contimod, the client library and `contimo` over the daemon vs --local.
if(TARGET contimo)
  add_executable(test_service_e2e_kinetostatic test_e2e_kinetostatic.cpp ${CONTIMO_DDS_TEST_SOURCES})
  target_link_libraries(test_service_e2e_kinetostatic PRIVATE contimo::client nlohmann_json::nlohmann_json
                                                              GTest::gtest_main)
  target_compile_definitions(test_service_e2e_kinetostatic PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                                   CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>"
                                                                   LOAD_PATH="$<TARGET_FILE:contimo-load>")
  add_dependencies(test_service_e2e_kinetostatic contimod contimo contimo-load)
  contimo_target_options(test_service_e2e_kinetostatic)
  gtest_discover_tests(test_service_e2e_kinetostatic DISCOVERY_TIMEOUT 30
                       PROPERTIES LABELS service TIMEOUT 90 RUN_SERIAL TRUE
                                  ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
endif()

# --- Hostile peers, churn, soak and packet loss (the hardening's promises, service/README.md) ------------------
# contimo_attacker: hand-made CDR on the request topic, eavesdroppers, idle routes, a type announced WITH its type
# objects (stranger.idl through fastddsgen -typeobject, generated here in the build folder, never committed; only
# the attacker links it, the daemon and the clients stay without type objects).
set(CONTIMO_STRANGER_DIR ${CMAKE_CURRENT_BINARY_DIR}/stranger_generated)
set(CONTIMO_STRANGER_SOURCES ${CONTIMO_STRANGER_DIR}/stranger.cxx ${CONTIMO_STRANGER_DIR}/strangerPubSubTypes.cxx
                             ${CONTIMO_STRANGER_DIR}/strangerTypeObject.cxx)
add_custom_command(
  OUTPUT ${CONTIMO_STRANGER_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CONTIMO_STRANGER_DIR}
  COMMAND ${FASTDDSGEN} -replace -typeobject -d ${CONTIMO_STRANGER_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/stranger.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hostile/stranger.idl
  COMMENT "fastddsgen -typeobject stranger.idl (attacker only)"
  VERBATIM)
add_executable(contimo_attacker hostile/contimo_attacker.cpp ${CONTIMO_STRANGER_SOURCES} ${CONTIMO_DDS_TEST_SOURCES})
target_include_directories(contimo_attacker PRIVATE ${CONTIMO_STRANGER_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/hostile)
target_link_libraries(contimo_attacker PRIVATE contimo::client CLI11::CLI11)
contimo_target_options(contimo_attacker)
# Generated code is not ours to warn about.
set_source_files_properties(${CONTIMO_STRANGER_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

add_executable(test_service_hostile test_hostile.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_hostile PRIVATE contimo::client GTest::gtest_main)
target_include_directories(test_service_hostile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_hostile PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                        ATTACKER_PATH="$<TARGET_FILE:contimo_attacker>")
add_dependencies(test_service_hostile contimod contimo_attacker)
contimo_target_options(test_service_hostile)
gtest_discover_tests(test_service_hostile DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# The guarded type supports' pre-scan: forged sequence lengths refused before Fast CDR allocates, valid samples
# (the largest plans included) decoded as sent. Its own main: it re-executes itself to measure peak memory.
add_executable(test_service_guarded_types test_guarded_types.cpp)
target_link_libraries(test_service_guarded_types PRIVATE contimo::idl GTest::gtest)
contimo_target_options(test_service_guarded_types)
gtest_discover_tests(test_service_guarded_types DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 60)

# The calibrate/backlash goals and the evaluate input through wire::validate (calibration_wire.hpp), and the
# design job's goal and result (design_wire.hpp).
add_executable(test_service_calibration_wire test_calibration_wire.cpp test_design_wire.cpp)
target_link_libraries(test_service_calibration_wire PRIVATE contimo::wire GTest::gtest_main)
contimo_target_options(test_service_calibration_wire)
gtest_discover_tests(test_service_calibration_wire DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 30)

# Churn, discovery and soak (RUN_SERIAL: each starts a daemon and measures timing). The 10^6-request soak is a
# DISABLED_ gtest, registered once more below as its own CTest test with the label soak, which deploy/setup.sh
# test (CI) excludes: run it with `ctest -L soak` (about 1-2 minutes).
add_executable(test_service_churn test_churn.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_churn PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_service_churn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_churn PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                      CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>"
                                                      LOAD_PATH="$<TARGET_FILE:contimo-load>")
add_dependencies(test_service_churn contimod contimo contimo-load)
contimo_target_options(test_service_churn)
gtest_discover_tests(test_service_churn DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 90 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
# Three daemons as one service on one feature domain (README.md, "Several daemons as one service"): answered once,
# spread, a SIGKILLed and a SIGTERMed instance (RUN_SERIAL: three daemons and a timed failover window; ~15 s);
# and the contimo CLI against two (test_multi_cli.cpp: status of every instance, --instance, --spread; ~6 s).
add_executable(test_service_multi test_multi.cpp test_multi_cli.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_multi PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_service_multi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_multi PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                      CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>")
add_dependencies(test_service_multi contimod contimo)
contimo_target_options(test_service_multi)
gtest_discover_tests(test_service_multi DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS "service" TIMEOUT 60 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
# The same across three network namespaces joined by a bridge (netns_multi.sh, simple discovery). Root only (exit
# 77 elsewhere); about 9 s.
add_test(NAME service.netns.ThreeHosts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_multi.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-load>)
set_tests_properties(service.netns.ThreeHosts PROPERTIES LABELS netns TIMEOUT 120 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
# The same with the Fast DDS Discovery Server (fast-discovery-server on h1, deploy/profiles/discovery-server.xml)
# on a network without multicast (about 11 s).
find_program(CONTIMO_FAST_DISCOVERY_SERVER fast-discovery-server)  # Debian: fastdds-tools (deploy/setup.sh)
if(CONTIMO_FAST_DISCOVERY_SERVER)
  add_test(NAME service.netns.ThreeHostsDiscoveryServer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_multi.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-load>
                   --discovery-server ${CONTIMO_FAST_DISCOVERY_SERVER} ${CONTIMO_SOURCE_PROFILE_DIR})
  set_tests_properties(service.netns.ThreeHostsDiscoveryServer PROPERTIES LABELS netns TIMEOUT 120 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
else()
  message(STATUS "fast-discovery-server not found (Debian: fastdds-tools): no Discovery Server test")
endif()
add_test(NAME service.soak.OneMillionRequests
         COMMAND test_service_churn --gtest_also_run_disabled_tests --gtest_filter=Soak.DISABLED_OneMillionRequestsFromSixteenClients)
set_tests_properties(service.soak.OneMillionRequests PROPERTIES LABELS soak TIMEOUT 900 RUN_SERIAL TRUE
                     ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# Packet loss and delay in a network namespace of its own (netem on its loopback): needs root and the kernel's
# netem; exit 77 (skipped) where a namespace cannot be made or netem is missing. Its domain cannot meet another
# test's: the namespace has its own loopback.
add_test(NAME service.netns.PacketLossAndDelay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_loss.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-load>
                 ${CONTIMO_SOURCE_PROFILE_DIR}/loopback.xml)
set_tests_properties(service.netns.PacketLossAndDelay PROPERTIES LABELS netns TIMEOUT 240 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77 ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# The same loss and delay without netem (this kernel has none): contimo_loss_shim (tests/support/loss_shim.cpp),
# preloaded into the daemon and both clients, drops and delays their loopback UDP datagrams. Labels loss and netns
# (where users look for the netem test); about 30 s, in CI.
add_test(NAME service.loss.PacketLossAndDelay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/loss_shim.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-load>
                 $<TARGET_FILE:contimo_check_client> $<TARGET_FILE:contimo_loss_shim>
                 ${CONTIMO_SOURCE_PROFILE_DIR}/loopback.xml)
set_tests_properties(service.loss.PacketLossAndDelay PROPERTIES LABELS "service;loss;netns" TIMEOUT 150 RUN_SERIAL TRUE
                     ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# Wire compatibility: the golden request bytes (tests/wire/golden/) from a raw writer to a real contimod, the replies
# decoded by today's client (RUN_SERIAL: a daemon of its own, timing-free but on the e2e domains).
add_executable(test_service_wire_compat test_wire_compat.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_wire_compat PRIVATE contimo::client contimo_wire_golden GTest::gtest_main)
target_include_directories(test_service_wire_compat PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_wire_compat PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CONTIMO_WIRE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/wire/golden")
add_dependencies(test_service_wire_compat contimod contimo-ipopt-worker)
contimo_target_options(test_service_wire_compat)
gtest_discover_tests(test_service_wire_compat DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# Calibration over the daemon (issue 12): calibrate/backlash jobs and evaluate against `contimo --local`, owner-only
# cancel, malformed and oversized measurement files, SIGHUP reloading the robot directory. Domains 220..229 (Fast DDS ends at 232).
add_executable(test_service_e2e_calibration test_e2e_calibration.cpp)
target_link_libraries(test_service_e2e_calibration PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_service_e2e_calibration PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>" CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
add_dependencies(test_service_e2e_calibration contimod contimo contimo-ipopt-worker)
contimo_target_options(test_service_e2e_calibration)
gtest_discover_tests(test_service_e2e_calibration DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# The design study as daemon jobs (test_e2e_design.cpp): the daemon's study is the local one, progress and cancel,
# refusals, and two daemons taking a slice each (~15 s; RUN_SERIAL: the cancelled study keeps both cores busy).
add_executable(test_service_e2e_design test_e2e_design.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_e2e_design PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_service_e2e_design PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_e2e_design PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                           CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>")
add_dependencies(test_service_e2e_design contimod)
if(NOT CONTIMO_TSAN)  # the TSan suite runs only its client-library test (label tsan below): no CLI to build there
  add_dependencies(test_service_e2e_design contimo)
endif()
contimo_target_options(test_service_e2e_design)
gtest_discover_tests(test_service_e2e_design DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS "service" TIMEOUT 120 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# gtest_discover_tests (CMake 3.25) flattens a list in PROPERTIES ("LABELS a;b" sets LABELS=a and a property
# named b), so the kinetostatic and constrained service tests get their extra labels from a CTest include file
# that runs after the discovered tests are defined (TEST_INCLUDE_FILES are read in order).
set(CONTIMO_FEATURE_LABELS_FILE ${CMAKE_CURRENT_BINARY_DIR}/feature_labels.cmake)
file(WRITE ${CONTIMO_FEATURE_LABELS_FILE}
     "foreach(t IN LISTS test_service_kinetostatic_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;kinetostatic\")\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_e2e_kinetostatic_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;kinetostatic;cli\")\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_engine_constrained_TESTS test_service_e2e_constrained_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;constrained\")\n"
     "endforeach()\n"
     # The ThreadSanitizer suite (deploy/setup.sh --tsan test, run by CI): the engine and its lanes with a fake
     # transport (jobs included), the fair queue, and the daemon with real clients. Not the constrained tests: their
     # Ipopt worker processes, instrumented too, ran past the tests' deadlines (deadline_exceeded, no race
     # report: 6 of 18 failed on this 2-core VM under load), and the lanes they use are the engine tests' Lane.
     "foreach(t IN LISTS test_service_engine_TESTS test_service_fair_queue_TESTS test_service_e2e_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;tsan\")\n"
     "endforeach()\n"
     # The design job's threads against its client's job driver (feedback on the DDS thread): the one design
     # test that needs no CLI.
     "foreach(t IN LISTS test_service_e2e_design_TESTS)\n"
     "  if(t MATCHES \"ProgressRisesAndACancel\")\n"
     "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;tsan\")\n"
     "  endif()\n"
     "endforeach()\n"
     # Hostile peers; the isolation and type-object ones are security findings too.
     "foreach(t IN LISTS test_service_hostile_TESTS)\n"
     "  if(t MATCHES \"Spoof|Eavesdrop|JobCancel|IdleReply|TypeAnnounced|Malformed|Oversized|PastTheirIdlBound|BadEnum\")\n"
     "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;hostile;security\")\n"
     "  else()\n"
     "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;hostile\")\n"
     "  endif()\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_guarded_types_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;hostile\")\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_churn_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;churn\")\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_e2e_calibration_TESTS test_service_calibration_wire_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;calibration\")\n"
     "endforeach()\n"
     "foreach(t IN LISTS test_service_wire_compat_TESTS)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"service;wire\")\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CONTIMO_FEATURE_LABELS_FILE})

# What the ThreadSanitizer suite (label tsan) needs, so a TSan build compiles only that (CI time): the test
# programs, the daemon and its Ipopt worker, and the clients the e2e tests start.
if(CONTIMO_TSAN)
  add_custom_target(contimo_tsan_suite DEPENDS test_service_engine test_service_fair_queue test_service_e2e
                    test_service_e2e_design contimod contimo-ipopt-worker contimo_check_client)
endif()

# The daemon's second announcement to a newcomer (service/daemon/announcer.hpp), watched by a bare participant.
add_executable(test_service_announcer test_announcer.cpp ${CONTIMO_DDS_TEST_SOURCES})
target_link_libraries(test_service_announcer PRIVATE contimo::client contimo::wire GTest::gtest_main)
target_include_directories(test_service_announcer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_service_announcer PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>")
add_dependencies(test_service_announcer contimod)
contimo_target_options(test_service_announcer)
gtest_discover_tests(test_service_announcer DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS service TIMEOUT 60 RUN_SERIAL TRUE ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")

# One-shot clients (issue: speed where users still wait): whole `contimo` processes asking once, sequentially and
# six at once (contimo-load one-shot), none may fail; contimo must not load the Ipopt/Ceres libraries.
add_test(NAME service.OneShotClients
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_shot.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo>
                 $<TARGET_FILE:contimo-load>)
set_tests_properties(service.OneShotClients PROPERTIES LABELS service TIMEOUT 180 RUN_SERIAL TRUE
                     ENVIRONMENT "${CONTIMO_SERVICE_TEST_ENV}")
# Fast DDS's own log messages through contimod's logger (--log-format json: JSON only). ~1 s.
add_test(NAME service.fastdds_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_log.sh $<TARGET_FILE:contimod>
                                          ${CMAKE_CURRENT_BINARY_DIR}/fastdds_log)
set_tests_properties(service.fastdds_log PROPERTIES LABELS service TIMEOUT 60)
