# skillbench_widgets: the Qt models, docks and dialogs of the main window.
# Qt3D draws the 3D view; it stays inside robot_view.cpp (deprecated from Qt 6.8).
find_package(Qt6 REQUIRED COMPONENTS 3DCore 3DRender 3DExtras 3DInput)

file(GLOB_RECURSE widgets_sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(skillbench_widgets STATIC ${widgets_sources})
sb_precompile(skillbench_widgets qt)
target_include_directories(skillbench_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(skillbench_widgets PRIVATE SKILLBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(skillbench_widgets PUBLIC
    skillbench_core Qt6::Widgets Qt6::Charts)
target_link_libraries(skillbench_widgets PRIVATE
    Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)

# Icons compiled in, so the window looks the same from the build tree and from a package.
qt_add_resources(skillbench_widgets skillbench_icons
    PREFIX /
    BASE ${SKILLBENCH_RESOURCE_DIR}
    FILES ${SKILLBENCH_RESOURCE_DIR}/icons/skillbench.svg)

# The .ts files are sources: lrelease turns them into .qm at build time, but lupdate only runs
# when someone builds `update_translations` (never in a normal build).
set(lupdate_options -no-obsolete -locations none)
qt_add_translations(skillbench_widgets
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/skillbench_tr.ts
    SOURCES ${widgets_sources}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS ${lupdate_options})

# English is the source language, but "%n demonstration(s)" still needs its English plural
# forms: skillbench_en.ts holds only those (lupdate -pluralonly), so it gets its own targets.
set(plural_ts ${PROJECT_SOURCE_DIR}/translations/skillbench_en.ts)
add_custom_target(skillbench_plurals)
qt_add_lupdate(skillbench_plurals
    TS_FILES ${plural_ts}
    SOURCES ${widgets_sources}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
    OPTIONS -pluralonly ${lupdate_options})
qt_add_lrelease(skillbench_plurals TS_FILES ${plural_ts} QM_FILES_OUTPUT_VARIABLE plural_qm)
add_dependencies(skillbench_widgets skillbench_plurals)
qt_add_resources(skillbench_widgets skillbench_plurals_qm
    PREFIX /i18n
    BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${plural_qm})
