# skillbench_widgets: the Qt models, docks and dialogs of the main window.
find_package(Qt6 REQUIRED COMPONENTS Concurrent)

file(GLOB widgets_sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(skillbench_widgets STATIC ${widgets_sources})
target_include_directories(skillbench_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(skillbench_widgets PRIVATE
    SKILLBENCH_VERSION="${PROJECT_VERSION}"
    SKILLBENCH_HOMEPAGE="${PROJECT_HOMEPAGE_URL}")
target_link_libraries(skillbench_widgets PUBLIC
    skillbench_core Qt6::Widgets Qt6::Charts Qt6::Concurrent)

# Icons compiled in, so the window looks the same from the build tree and from a package.
qt_add_resources(skillbench_widgets skillbench_icons
    PREFIX /
    BASE ${SKILLBENCH_RESOURCE_DIR}
    FILES ${SKILLBENCH_RESOURCE_DIR}/icons/skillbench.svg)

# The .ts files are sources: lrelease turns them into .qm at build time, but lupdate only runs
# when someone builds `update_translations` (never in a normal build). skillbench_en.ts holds
# only the English plural forms of "%n ..." strings.
qt_add_translations(skillbench_widgets
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/skillbench_tr.ts
             ${PROJECT_SOURCE_DIR}/translations/skillbench_en.ts
    SOURCES ${widgets_sources}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none)
