# skillbench: learning skills from demonstration with VQ-CNMP, a Qt6 workbench and a CLI.
cmake_minimum_required(VERSION 3.25)
project(skillbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Workbench for robot learning from demonstration"
        HOMEPAGE_URL "https://example.invalid/skillbench")

option(SKILLBENCH_NATIVE "Optimize for this machine (-march=native); OFF for packages" ON)
option(SKILLBENCH_BUILD_GUI "Build the Qt widgets and the skillbench GUI" ON)
option(SKILLBENCH_BUILD_TESTS "Build the tests" ON)
option(SKILLBENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SKILLBENCH_SANITIZE "Build core and its tests with AddressSanitizer + UBSan (no GUI)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false positives inside Eigen's vectorized kernels and libstdc++'s string code.
add_compile_options(-Wno-maybe-uninitialized -Wno-restrict)
# Cached so that a later automatic re-run of cmake (outside CI) keeps the choice.
set(_werror_default OFF)
if(DEFINED ENV{CI})
    set(_werror_default ON)
endif()
option(SKILLBENCH_WERROR "Treat warnings as errors (default ON when CI is set)" ${_werror_default})
if(SKILLBENCH_WERROR)
    add_compile_options(-Werror)
endif()
# Not with the sanitizers: GCC 12 then flags Eigen's AVX-512 reductions as uninitialized (a false
# positive that -Werror turns into a failed build), and the sanitizer build is not about speed.
if(SKILLBENCH_NATIVE AND NOT SKILLBENCH_SANITIZE)
    add_compile_options(-march=native)
endif()
if(SKILLBENCH_SANITIZE)
    set(SKILLBENCH_BUILD_GUI OFF)
    set(SKILLBENCH_BUILD_BENCH OFF)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()

# Core dependencies (no Qt).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fcl REQUIRED)
find_package(Threads REQUIRED)

set(SKILLBENCH_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
include(GNUInstallDirs)

add_subdirectory(core)
if(SKILLBENCH_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Test LinguistTools)
    qt_standard_project_setup()
    add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(SKILLBENCH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(SKILLBENCH_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(NOT SKILLBENCH_SANITIZE)
    add_subdirectory(packaging)
endif()
