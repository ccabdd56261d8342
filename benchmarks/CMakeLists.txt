# Every benchmarks/bench_*.cpp is one Google Benchmark executable. A file that defines its own
# main() (to print ratio tables) says so with the marker "hamilton-bench: custom-main".
find_package(benchmark REQUIRED)

file(GLOB hamilton_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS hamilton_bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE hamilton::hamilton hamilton_warnings benchmark::benchmark)
  file(STRINGS "${source}" custom_main REGEX "hamilton-bench: custom-main")
  if(NOT custom_main)
    target_link_libraries(${name} PRIVATE benchmark::benchmark_main)
  endif()
endforeach()
