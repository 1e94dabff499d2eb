# An application embedding ps1x from an installed package.
cmake_minimum_required(VERSION 3.25)
project(ps1x_consumer LANGUAGES CXX)
find_package(ps1x 0.1 CONFIG REQUIRED)
add_executable(ps1x_consumer main.cc)
target_link_libraries(ps1x_consumer PRIVATE ps1x::ps1x)
