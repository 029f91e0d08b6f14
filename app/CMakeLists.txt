# The two executables: thin mains that parse arguments, wire things up and call core.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_sources)
    add_executable(skillbench-cli ${cli_sources})
    target_link_libraries(skillbench-cli PRIVATE skillbench_core)
    install(TARGETS skillbench-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(SKILLBENCH_BUILD_GUI)
    file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
    qt_add_executable(skillbench ${gui_sources})
    target_link_libraries(skillbench PRIVATE skillbench_widgets)
    install(TARGETS skillbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
