# GUI tests: one QtTest program per tests/widgets/*_test.cpp, labelled `gui`.
# They need a display: run them under xvfb-run (scripts/test does), or with
# QT_QPA_PLATFORM=offscreen set by hand for the shell-only tests.
file(GLOB widget_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${widget_tests})
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_test$" "" stem ${stem})
    set(name test_widgets_${stem})
    if(SKILLBENCH_TSAN AND NOT name IN_LIST sb_threaded_tests)
        continue()
    endif()
    # The cluster's tasks run skillbench-cli, which the sanitizer builds do not test.
    if(name STREQUAL "test_widgets_training_cluster" AND (SKILLBENCH_SANITIZE OR SKILLBENCH_TSAN))
        continue()
    endif()
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE skillbench_widgets Qt6::Test)
    sb_precompile(${name} qt-test)
    target_compile_definitions(${name} PRIVATE SKILLBENCH_TEST_DATA="${SKILLBENCH_TEST_DATA}")
    if(name STREQUAL "test_widgets_training_cluster")
        target_compile_definitions(${name} PRIVATE SKILLBENCH_CLI="$<TARGET_FILE:skillbench-cli>")
        add_dependencies(${name} skillbench-cli)
    endif()
    add_test(NAME ${name} COMMAND ${name})
    # Generous: on a loaded 2-core machine llvmpipe renders a few frames per second.
    set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 600)
endforeach()
