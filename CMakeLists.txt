cmake_minimum_required(VERSION 3.25)
project(ActiveDoor VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ACTIVEDOOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ACTIVEDOOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own code only; generated code gets them turned off in cmake/ActiveDoorIdl.cmake.
set(ACTIVEDOOR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
    -Wno-sign-conversion -Werror=return-type)

find_package(fastrtps REQUIRED)
find_package(fastcdr REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# FCL 0.7 (Debian 12: libfcl-dev) ships a CMake config with the imported target `fcl`; its
# pkg-config file forces -std=c++11, so the config is the way in.
find_package(fcl 0.7 REQUIRED CONFIG)
# OMPL 1.5 (Debian 12: libompl-dev): its CMake config sets variables only, and Debian's
# pkg-config file is broken, so the config's directories become one imported target here. Only
# libompl itself is linked: OMPL_LIBRARIES also names the Boost development .so files, which
# libompl-dev does not install (libompl.so carries its Boost dependencies itself). Only the OMPL
# include directory is added (as a system one), not the /usr/include the config lists too.
find_package(ompl 1.5 REQUIRED CONFIG)
find_library(ACTIVEDOOR_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(activedoor_ompl INTERFACE IMPORTED)
target_include_directories(activedoor_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(activedoor_ompl INTERFACE ${ACTIVEDOOR_OMPL_LIBRARY})
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(FASTDDSGEN fastddsgen REQUIRED)

include(CTest)
find_package(GTest REQUIRED)
include(GoogleTest)
# Test discovery runs every test binary once at build time. On a busy machine an ASan binary
# takes longer than the default 5 s to list its tests (seen: sim_runner_unit_tests), which
# failed the build; every discovery gets 120 s.
function(gtest_discover_tests target)
  _gtest_discover_tests(${target} ${ARGN} DISCOVERY_TIMEOUT 120)
endfunction()
include(cmake/ActiveDoorIdl.cmake)
include(cmake/ActiveDoorDbc.cmake)

# Applies the project's warning set to a target of our own code.
function(activedoor_warnings target)
  target_compile_options(${target} PRIVATE ${ACTIVEDOOR_WARNINGS})
endfunction()

add_subdirectory(idl)
add_subdirectory(hal)
add_subdirectory(sim)
add_subdirectory(components)
add_subdirectory(tools)
add_subdirectory(tests)
