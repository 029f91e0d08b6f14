# skillbench: learning skills from demonstration with VQ-CNMP, a Qt6 workbench and a CLI.
cmake_minimum_required(VERSION 3.25)
project(skillbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Workbench for robot learning from demonstration"
        HOMEPAGE_URL "https://example.invalid/skillbench")

option(SKILLBENCH_NATIVE "Optimize for this machine (-march=native); OFF for packages" ON)
option(SKILLBENCH_BUILD_GUI "Build the Qt widgets and the skillbench GUI" ON)
option(SKILLBENCH_BUILD_TESTS "Build the tests" ON)
option(SKILLBENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SKILLBENCH_SANITIZE "Build with AddressSanitizer + UBSan (no benchmarks, no packaging)" OFF)
option(SKILLBENCH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies the sanitizers)" OFF)
option(SKILLBENCH_TSAN "Build with ThreadSanitizer: the libraries and the threaded tests only" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false positives inside Eigen's vectorized kernels and libstdc++'s string code.
    add_compile_options(-Wno-maybe-uninitialized -Wno-restrict)
endif()
# Cached so that a later automatic re-run of cmake (outside CI) keeps the choice.
set(_werror_default OFF)
if(DEFINED ENV{CI})
    set(_werror_default ON)
endif()
option(SKILLBENCH_WERROR "Treat warnings as errors (default ON when CI is set)" ${_werror_default})
if(SKILLBENCH_WERROR)
    add_compile_options(-Werror)
endif()
if(SKILLBENCH_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SKILLBENCH_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ...")
    endif()
    set(SKILLBENCH_SANITIZE ON)
    # Coverage feedback for the fuzzer in every library; only the fuzz targets link its main.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SKILLBENCH_TSAN AND SKILLBENCH_SANITIZE)
    message(FATAL_ERROR "ThreadSanitizer and AddressSanitizer need separate builds")
endif()
# Not with the sanitizers: GCC 12 then flags Eigen's AVX-512 reductions as uninitialized (a false
# positive that -Werror turns into a failed build), and the sanitizer build is not about speed.
if(SKILLBENCH_NATIVE AND NOT SKILLBENCH_SANITIZE AND NOT SKILLBENCH_TSAN)
    add_compile_options(-march=native)
endif()
if(SKILLBENCH_SANITIZE)
    set(SKILLBENCH_BUILD_BENCH OFF)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()
if(SKILLBENCH_TSAN)
    set(SKILLBENCH_BUILD_BENCH OFF)
    add_compile_options(-fsanitize=thread)
    add_link_options(-fsanitize=thread)
endif()

# Precompiled headers for the clang builds (the sanitizer and fuzz builds of scripts/test): the
# standard, Eigen and JSON headers nearly every file includes, and GoogleTest or the Qt widget
# headers where those are used. A target gets them with sb_precompile(target core|test|qt|qt-test).
# Not with GCC 12: through a precompiled header, libstdc++'s own false positives
# (-Warray-bounds, -Wstringop-overflow in std::string) are no longer hidden as system-header ones.
option(SKILLBENCH_PCH "Precompile the common headers in clang builds (quicker builds)" ON)
set(sb_pch_core "${CMAKE_CURRENT_SOURCE_DIR}/core/model/eigen_gcc12.h"
    <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
    <stdexcept> <string> <string_view> <vector> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>)
set(sb_pch_test ${sb_pch_core} <gtest/gtest.h>)
set(sb_pch_qt ${sb_pch_core} <QObject> <QString> <QWidget> <QLabel> <QPushButton> <QComboBox>
    <QVBoxLayout> <QHBoxLayout>)
set(sb_pch_qt-test ${sb_pch_qt} <QTest> <QSignalSpy>)
function(sb_precompile target kind)
    if(SKILLBENCH_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        target_precompile_headers(${target} PRIVATE ${sb_pch_${kind}})
    endif()
endfunction()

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
if(NOT SKILLBENCH_TSAN)
    add_subdirectory(app)
endif()
if(SKILLBENCH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(SKILLBENCH_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(NOT SKILLBENCH_SANITIZE AND NOT SKILLBENCH_TSAN)
    add_subdirectory(packaging)
endif()
