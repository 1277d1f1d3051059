# An out-of-tree project using an installed locogen: derive a new robot at build time with
# locogen_add_model(), link its kernels and the runtime, and evaluate a kernel.
#   cmake -S examples/custom_model -B build-example -DCMAKE_PREFIX_PATH=<locogen install prefix>
cmake_minimum_required(VERSION 3.25)
project(locogen_custom_model LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(locogen 0.1 REQUIRED)

locogen_add_model(four_link_crawler SPEC four_link_crawler.yaml)

add_executable(custom_model main.cpp)
target_link_libraries(custom_model PRIVATE locogen::four_link_crawler)
