# A downstream colcon package, written the way a ROS 2 node uses hamilton.
cmake_minimum_required(VERSION 3.16)
project(hamilton_consumer LANGUAGES CXX)

find_package(hamilton REQUIRED)

add_executable(node src/node.cpp)
target_link_libraries(node PRIVATE hamilton::hamilton)

include(CTest)
if(BUILD_TESTING)
  add_test(NAME hamilton_consumer.product COMMAND node)
endif()

install(TARGETS node DESTINATION lib/${PROJECT_NAME})
