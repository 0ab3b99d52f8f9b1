# A user's own project against an installed sloshSPH (tests/install/runInstallTest builds it):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<sloshSPH prefix> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(externalTerm LANGUAGES CXX)

find_package(sloshSPH 0.1 REQUIRED)

add_executable(externalTermCheck externalTermCheck.C)
target_link_libraries(externalTermCheck PRIVATE sloshSPH::sphModels)
