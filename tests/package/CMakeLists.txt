# The installed SDK used from outside the tree (label package): cmake --install into build/sdk-prefix, then
# examples/consumer/ built against it (ccache) and run against the installed contimod. ~20 s warm.
add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 300)
# The Debian packages (labels package, container): cpack, then apt installs the runtime package in a fresh
# Debian 12 container and examples/consumer/ (built against the unpacked contimo-dev) runs there against the
# packaged contimod. Not in sanitizer builds (the packages do not depend on them, as the image).
if(NOT CONTIMO_SANITIZE AND NOT CONTIMO_TSAN)
  add_test(NAME package.deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(package.deb PROPERTIES LABELS "package;container" TIMEOUT 600 SKIP_RETURN_CODE 77
                       RESOURCE_LOCK contimo_base_image)
endif()
