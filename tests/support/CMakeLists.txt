# Shared test support: the allocation counter (a replaced global operator new, so an OBJECT library linked
# only where allocations are counted) and the benchmark main with same-run ratio reporting.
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
