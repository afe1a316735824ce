# An application outside the SDK's tree that uses only the installed package:
# find_package(c2g2) and c2g2::c2g2. Built and run by tests/capi/consumer_test.cmake.
cmake_minimum_required(VERSION 3.18)
project(c2g2_consumer LANGUAGES C)
find_package(c2g2 0.1 REQUIRED)
add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(consumer PRIVATE c2g2::c2g2)
