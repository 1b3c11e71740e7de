# A project outside shadeproof that uses its installed package (docs/library.md):
#
#   cmake --install build --prefix /opt/shadeproof
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/opt/shadeproof
#   cmake --build build-consumer && build-consumer/consumer
#
# tests/install builds and runs it against a freshly installed tree.
cmake_minimum_required(VERSION 3.25)
project(shadeproof_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(shadeproof 0.1 CONFIG REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE shadeproof::formulas shadeproof::reference
                                       shadeproof::compare)

# Your formulas in your own GoogleTest: shadeproof::testing (needs GoogleTest).
find_package(GTest CONFIG)
if(TARGET GTest::gtest_main AND TARGET shadeproof::testing)
  add_executable(consumer_tests consumer_tests.cpp)
  target_link_libraries(consumer_tests PRIVATE shadeproof::testing GTest::gtest_main)
endif()

# Your formulas in shadeproof's accuracy report: a variant library for
# `shadeproof formulas --variant NAME=libconsumer_variant.so`.
add_library(consumer_variant MODULE consumer_variant.cpp)
target_link_libraries(consumer_variant PRIVATE shadeproof::formulas)  # for its include path
