# Deployment tests.
#   security:  DDS Security on loopback, no containers (a test PKI made by deploy/security/make-test-pki.sh).
#   container: the image built and run with podman (tests/deploy/test_container.sh; skips with exit 77 only
#              when this machine cannot start containers at all).
if(NOT TARGET contimod OR NOT TARGET contimo)
  return()
endif()

add_executable(contimo_secure_probe secure_probe.cpp)
target_link_libraries(contimo_secure_probe PRIVATE contimo::wire)
contimo_target_options(contimo_secure_probe)

# With contimo-gateway built (libcpp-httplib-dev found), the test also runs it under DDS Security.
set(contimo_security_gateway "")
if(TARGET contimo-gateway)
  set(contimo_security_gateway $<TARGET_FILE:contimo-gateway>)
endif()
add_test(NAME deploy.security
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_security.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo>
                 $<TARGET_FILE:contimo_secure_probe> ${CMAKE_CURRENT_BINARY_DIR}/security ${contimo_security_gateway})
set_tests_properties(deploy.security PROPERTIES LABELS "security;deploy" TIMEOUT 240)

# The systemd unit: systemd-analyze verify, its hardening, and contimod's READY=1/STOPPING=1 (~2 s).
add_test(NAME deploy.systemd COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd.sh $<TARGET_FILE:contimod>
                                     ${CMAKE_CURRENT_BINARY_DIR}/systemd)
set_tests_properties(deploy.systemd PROPERTIES LABELS deploy TIMEOUT 60)

# The image does not depend on the host build's sanitizer flags: CI's ASan/TSan runs of the suite would only
# build the same image a second time (several minutes on 2 cores).
if(NOT CONTIMO_SANITIZE AND NOT CONTIMO_TSAN)
  add_test(NAME deploy.container
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_container.sh $<TARGET_FILE:contimo>)
  # RUN_SERIAL: the image build takes both cores for minutes, and the stop-within-2-s and /dev/shm checks
  # should not race other tests' daemons.
  # RESOURCE_LOCK: package.deb (tests/package) uses the same base image, which either test may build and remove.
  set_tests_properties(deploy.container PROPERTIES LABELS "container;deploy" TIMEOUT 1500 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77 RESOURCE_LOCK contimo_base_image)
endif()
