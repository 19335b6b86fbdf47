include(GoogleTest)
add_subdirectory(support)
add_subdirectory(solver)
if(CONTIMO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CONTIMO_BUILD_SERVICE)
  add_subdirectory(wire)
  add_subdirectory(service)
  add_subdirectory(deploy)
  add_subdirectory(package)  # the installed SDK from outside the tree
  add_subdirectory(cli)      # exit statuses and --version of every program
  if(TARGET contimo-cyclone)
    add_subdirectory(interop)  # the Cyclone DDS client against contimod
  endif()
  if(TARGET contimo-gateway)
    add_subdirectory(gateway)  # contimo-gateway over HTTP
    add_subdirectory(browser)  # and its page in a headless Chromium
  endif()
endif()
# One test folder per feature library (CONTIMO_SKIP_FEATURES leaves one out on purpose).
foreach(dir trajectory kinetostatic constrained calibration)
  if(NOT dir IN_LIST CONTIMO_SKIP_FEATURES)
    add_subdirectory(${dir})
  endif()
endforeach()
