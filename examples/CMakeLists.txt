# Every examples/*.cpp is one program.
file(GLOB hamilton_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS hamilton_example_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(example_${name} "${source}")
  target_link_libraries(example_${name} PRIVATE hamilton::hamilton hamilton_warnings)
endforeach()
