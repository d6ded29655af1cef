# An application outside golem's tree, built against an installed golem.
cmake_minimum_required(VERSION 3.25)
project(golem_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(golem CONFIG REQUIRED)
add_executable(paper_trace_app main.cpp)
target_link_libraries(paper_trace_app PRIVATE golem::golem)
