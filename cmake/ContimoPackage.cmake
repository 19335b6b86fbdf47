# Debian packages (CPack, DEB generator), from the same install rules as `cmake --install`:
#   contimo      the programs, the local-solvers module, robot files, profiles, the systemd unit, man pages
#                (install component "runtime": every install() rule without a COMPONENT of its own)
#   contimo-dev  the static libraries, public headers, the IDL and the CMake package (component "dev")
# Build them with `cpack --config build/CPackConfig.cmake -B build/deb` (tests/package/deb.sh does, then
# installs them with apt in a fresh Debian 12 container). Installed under /usr, so contimod finds its robots
# and profiles in /usr/share/contimo and find_package(contimo) needs no prefix path.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME contimo)
set(CPACK_PACKAGE_VENDOR "contimo")
set(CPACK_PACKAGE_CONTACT "contimo maintainers <contimo@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "DDS motion service for parallel continuum robots")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CONTIMO_PACKAGE_PREFIX})
# The packages are for deployment: stripped, like the container image (the build tree keeps the debug info).
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME contimo)
# Depends of the runtime package: dpkg-shlibdeps reads the shared libraries the programs and the module load and
# names the Debian packages owning them (Fast DDS, Ipopt, Ceres, ...), so a new dependency needs no edit here.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "DDS motion service for parallel continuum robots
 contimod (the daemon) with its Ipopt worker, the contimo command line client, contimo-load and the other
 client programs, the shipped robot descriptions, the DDS profiles and a systemd unit.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME contimo-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE amd64)
# Depends of the -dev package: what contimoConfig.cmake's find_dependency() calls and the static libraries'
# link interfaces need (cmake/contimoConfig.cmake.in), plus the programs of the same version.
set(contimo_dev_depends "contimo (= ${PROJECT_VERSION})" libeigen3-dev nlohmann-json3-dev)
if(TARGET contimo_constrained)
  list(APPEND contimo_dev_depends coinor-libipopt-dev pkg-config)
endif()
if(TARGET contimo_calibration)
  list(APPEND contimo_dev_depends libceres-dev)
endif()
if(TARGET contimo_client)
  list(APPEND contimo_dev_depends libfastrtps-dev libfastcdr-dev)
endif()
string(REPLACE ";" ", " CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${contimo_dev_depends}")
set(CPACK_DEBIAN_DEV_DESCRIPTION
    "contimo SDK: libraries, headers, IDL and CMake package
 find_package(contimo 0.2 CONFIG REQUIRED) and contimo::client (or contimo::solver and its feature libraries);
 share/contimo/idl/contimo.idl for applications built on another DDS vendor.")
include(CPack)
