# A program outside the contimo tree that uses the installed SDK: configure with
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<contimo's install prefix>
cmake_minimum_required(VERSION 3.22)
project(contimo_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(contimo 0.2 CONFIG REQUIRED)
add_executable(contimo-consumer main.cpp)
target_link_libraries(contimo-consumer PRIVATE contimo::client)
