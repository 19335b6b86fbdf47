# The gateway's page in a headless Chromium (label browser; run_browser_test.sh says what it needs).
add_test(NAME gateway.browser.Page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:contimod> $<TARGET_FILE:contimo-gateway>
                 $<TARGET_FILE:contimo> $<TARGET_FILE:contimo-load> ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(gateway.browser.Page PROPERTIES LABELS "gateway;browser" TIMEOUT 180)
