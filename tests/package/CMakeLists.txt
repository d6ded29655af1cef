# An application outside golem's tree, built against an installed golem:
# find_package and target_link_libraries are all it needs (golem::golem
# brings C++17 and threads with it).
cmake_minimum_required(VERSION 3.25)
project(golem_package_consumer LANGUAGES CXX)
find_package(golem CONFIG REQUIRED)
add_executable(paper_trace_app main.cpp)
target_link_libraries(paper_trace_app PRIVATE golem::golem)
