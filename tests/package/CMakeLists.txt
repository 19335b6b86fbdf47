# The installed SDK used from outside the tree (label package): cmake --install into build/sdk-prefix, then
# examples/consumer/ built against it (ccache) and run against the installed contimod. ~20 s warm.
add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 300)
