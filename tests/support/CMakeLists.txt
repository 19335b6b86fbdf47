# Shared test support: the allocation counter (a replaced global operator new, so an OBJECT library linked
# only where allocations are counted), the benchmark main with same-run ratio reporting, and the shipped robots
# with seeded sampling for the solver and calibration tests (header only).
add_library(contimo_test_robots INTERFACE)
target_include_directories(contimo_test_robots INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contimo_test_robots INTERFACE contimo::solver GTest::gmock)

add_library(contimo_test_allocations OBJECT allocations.cpp)
target_include_directories(contimo_test_allocations PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
contimo_target_options(contimo_test_allocations)
# The replaced operator new/delete pair uses malloc/free on purpose.
target_compile_options(contimo_test_allocations PRIVATE -Wno-mismatched-new-delete)

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_library(contimo_bench_main STATIC bench_main.cpp)
  target_include_directories(contimo_bench_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(contimo_bench_main PUBLIC benchmark::benchmark)
  contimo_target_options(contimo_bench_main)
endif()

# The packet-loss shim (LD_PRELOAD, tests only): drops and delays loopback UDP datagrams where the kernel has no
# netem (loss_shim.cpp says how; tests/service/loss_shim.sh runs the daemon and clients under it). Built without
# the sanitizer flags the other targets inherit: it is preloaded into processes before their sanitizer runtime and
# must not pull one in itself.
find_package(Threads REQUIRED)
add_library(contimo_loss_shim MODULE loss_shim.cpp)
set_property(TARGET contimo_loss_shim PROPERTY COMPILE_OPTIONS "")
set_property(TARGET contimo_loss_shim PROPERTY LINK_OPTIONS "")
target_link_libraries(contimo_loss_shim PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
contimo_target_options(contimo_loss_shim)
