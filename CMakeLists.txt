cmake_minimum_required(VERSION 3.22)
project(contimo VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The one definition of the version every program reports (status topic, logs, --version).
add_compile_definitions(CONTIMO_VERSION="${PROJECT_VERSION}")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# RelWithDebInfo at -O3, not CMake's -O2: the Eigen-heavy kinetostatic solver is 4x faster at -O3 (GCC 12, cold IK
# 4.9 -> 1.2 ms CPU in contimo_kinetostatic_bench), and the debug info stays for backtraces from the field. Only
# CMake's untouched default is replaced; a value given with -D stands.
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG" CACHE STRING "Flags for RelWithDebInfo builds" FORCE)
endif()

option(CONTIMO_WERROR "Treat compiler warnings as errors" OFF)
option(CONTIMO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CONTIMO_TSAN "Build with ThreadSanitizer (service tests)" OFF)
option(CONTIMO_BUILD_SERVICE "Build the DDS daemon and DDS clients (needs Fast DDS)" ON)
option(CONTIMO_BUILD_TESTS "Build the tests" ON)
option(CONTIMO_BUILD_BENCHMARKS "Build the benchmarks" ON)
set(CONTIMO_SKIP_FEATURES "" CACHE STRING "Feature folders to leave out, e.g. kinetostatic;constrained (developer builds)")
# libFuzzer targets (tests/fuzz/, clang only): ASan+UBSan and coverage on every library, -fsanitize=fuzzer on the
# targets. Everything else (daemon, clients, worker) leaves the default build: only the fuzzers and what they link
# are built. deploy/fuzz.sh configures it (folder build-fuzz).
option(CONTIMO_FUZZ "Build the libFuzzer targets under tests/fuzz (clang, ASan+UBSan)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ContimoTargetOptions)

# Where the shipped robot descriptions live when running from the build tree.
set(CONTIMO_SOURCE_ROBOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy/robots)
set(CONTIMO_SOURCE_PROFILE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy/profiles)
# The Debian packages' prefix (cmake/ContimoPackage.cmake); the SDK's libraries look for the profiles there too.
set(CONTIMO_PACKAGE_PREFIX /usr)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# A fuzz build keeps only what the fuzz targets link (EXCLUDE_FROM_ALL: built when a fuzzer depends on it).
set(contimo_subdir_mode "")
if(CONTIMO_FUZZ)
  set(contimo_subdir_mode EXCLUDE_FROM_ALL)
endif()
# Install rules without a COMPONENT of their own (programs, robots, profiles) belong to "runtime", the contimo
# Debian package; the SDK's rules (cmake/ContimoInstall.cmake) say "dev" (contimo-dev).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
add_subdirectory(solver ${contimo_subdir_mode})
if(CONTIMO_BUILD_SERVICE)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_package(spdlog REQUIRED)
  add_subdirectory(idl ${contimo_subdir_mode})
  add_subdirectory(service ${contimo_subdir_mode})
endif()
add_subdirectory(clients ${contimo_subdir_mode})

if(CONTIMO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(CONTIMO_FUZZ)
  if(NOT CONTIMO_BUILD_SERVICE)
    message(FATAL_ERROR "CONTIMO_FUZZ fuzzes the wire types: it needs CONTIMO_BUILD_SERVICE")
  endif()
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY deploy/robots/ DESTINATION share/contimo/robots)
install(DIRECTORY deploy/profiles/ DESTINATION share/contimo/profiles)
if(NOT CONTIMO_FUZZ)
  include(ContimoInstall)  # the SDK: libraries, headers, the IDL, find_package(contimo)
  if(TARGET contimod)
    include(ContimoSystemd)  # contimod.service
  endif()
  include(ContimoManPages)  # man pages from --help (help2man)
  include(ContimoPackage)  # CPack: the contimo and contimo-dev Debian packages
endif()
