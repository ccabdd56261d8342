# Every benchmarks/bench_*.cpp is one Google Benchmark executable.
find_package(benchmark REQUIRED)

file(GLOB hamilton_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS hamilton_bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE hamilton::hamilton hamilton_warnings benchmark::benchmark benchmark::benchmark_main)
endforeach()
