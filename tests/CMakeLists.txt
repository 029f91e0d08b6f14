# Tests mirror core/ and widgets/. Each folder under tests/core becomes one GoogleTest program
# (test_core_<folder>); files named *_slowtest.cpp go into a separate program labelled `slow`.
# A program links only its own module's library (and what that links), so a module that needs
# a later one fails to link here; tests that build their inputs with a later module say so.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SKILLBENCH_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

set(sb_test_links_data skillbench_data skillbench_sim)  # demos from the kitchen demonstrator
set(sb_test_links_sim skillbench_sim skillbench_discovery)  # labeler checks use the metrics

# A ThreadSanitizer build (SKILLBENCH_TSAN) builds only the programs whose code runs on several
# threads: the fold's worker pool, the mesh cache, OSMesa renders, the HTTP client and its
# loopback servers, and the GUI's background tasks.
set(sb_threaded_tests test_core_util test_core_robot test_core_discovery test_core_render
    test_core_vlm test_widgets_training test_widgets_labeling test_widgets_plan_panel
    test_widgets_proposals)
function(sb_add_gtest name label links)
    if(SKILLBENCH_TSAN AND NOT name IN_LIST sb_threaded_tests)
        return()
    endif()
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE ${links} sb_opencv_imgcodecs GTest::gtest GTest::gtest_main)
    sb_precompile(${name} test)
    set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    target_compile_definitions(${name} PRIVATE SKILLBENCH_TEST_DATA="${SKILLBENCH_TEST_DATA}")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB core_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(dir ${core_test_dirs})
    if(IS_DIRECTORY ${dir})
        get_filename_component(module ${dir} NAME)
        file(GLOB fast CONFIGURE_DEPENDS ${dir}/*_test.cpp)
        file(GLOB slow CONFIGURE_DEPENDS ${dir}/*_slowtest.cpp)
        set(links skillbench_${module})
        if(DEFINED sb_test_links_${module})
            set(links "${sb_test_links_${module}}")
        endif()
        if(fast)
            sb_add_gtest(test_core_${module} unit "${links}" ${fast})
        endif()
        if(slow)
            sb_add_gtest(test_core_${module}_slow slow "${links}" ${slow})
        endif()
    endif()
endforeach()

# The second demonstration generator as a program, for evaluations outside the tests.
add_executable(foreign-demos tools/foreign_demos.cpp)
target_link_libraries(foreign-demos PRIVATE skillbench_sim)
set_target_properties(foreign-demos PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

if(NOT SKILLBENCH_SANITIZE AND NOT SKILLBENCH_TSAN)
    # CLI tests run the real skillbench-cli binary on files on disk.
    file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
    if(cli_tests)
        sb_add_gtest(test_cli cli skillbench_core ${cli_tests})
        target_compile_definitions(test_cli PRIVATE
            SKILLBENCH_CLI="$<TARGET_FILE:skillbench-cli>")
        add_dependencies(test_cli skillbench-cli)
    endif()
endif()

if(NOT SKILLBENCH_TSAN)
    add_subdirectory(fuzz)
endif()

if(SKILLBENCH_BUILD_GUI)
    add_subdirectory(widgets)
endif()

# No core module includes a later one (the order in docs/architecture.md).
add_test(NAME module_order COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-module-order
                                   ${PROJECT_SOURCE_DIR})
set_tests_properties(module_order PROPERTIES LABELS unit)
