# A project of a user's own: built against an installed cdprbound (find_package), not the tree.
cmake_minimum_required(VERSION 3.18)
project(cdprbound_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cdprbound 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cdprbound::cdprbound)
