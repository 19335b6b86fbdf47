add_subdirectory(common)  # the JSON both contimo and contimo-gateway print
add_subdirectory(contimo)
add_subdirectory(pick_and_place)
if(CONTIMO_BUILD_SERVICE)
  # The DDS client library (on the protocol library in idl/, never on service/) and the load tool.
  add_subdirectory(lib)
  add_subdirectory(load)
  # contimo-gateway: HTTP API, metrics and the live page, on cpp-httplib (Debian libcpp-httplib-dev: the header
  # and a shared library, found by pkg-config).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPPHTTPLIB IMPORTED_TARGET GLOBAL cpp-httplib)
  if(CPPHTTPLIB_FOUND)
    add_subdirectory(gateway)
  else()
    message(WARNING "cpp-httplib not found (Debian: libcpp-httplib-dev, deploy/setup.sh installs it): no contimo-gateway")
  endif()
endif()
# A C client on Eclipse Cyclone DDS (vendor interop): only where Cyclone DDS and its idlc are installed.
find_package(CycloneDDS CONFIG QUIET)
option(CONTIMO_BUILD_CYCLONE "Build contimo-cyclone, the Cyclone DDS client (needs cyclonedds-dev and idlc)" ${CycloneDDS_FOUND})
if(CONTIMO_BUILD_CYCLONE AND NOT CONTIMO_FUZZ)
  if(NOT CycloneDDS_FOUND)
    message(FATAL_ERROR "CONTIMO_BUILD_CYCLONE needs Cyclone DDS (Debian: cyclonedds-dev cyclonedds-tools)")
  endif()
  add_subdirectory(cyclone)
endif()
