# A project of one's own on top of an installed teamtask (docs/api.md):
#   cmake --install build --prefix /opt/teamtask
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/opt/teamtask
#   cmake --build build-example && build-example/solve_example [instance.json]
cmake_minimum_required(VERSION 3.20)
project(teamtask_example LANGUAGES CXX)

find_package(teamtask CONFIG REQUIRED)

add_executable(solve_example solve_example.cpp)
target_compile_features(solve_example PRIVATE cxx_std_20)
target_link_libraries(solve_example PRIVATE teamtask::teamtask)
