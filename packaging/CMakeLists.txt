# Install layout of the data files and CPack's Debian package. Build, then run `cpack` in the
# build folder (or `cmake --build . --target package`, which builds first).
# For a package meant for other machines configure with
#   -DCMAKE_INSTALL_PREFIX=/usr -DSKILLBENCH_NATIVE=OFF
# so the binaries look for resources in /usr/share/skillbench and run on any x86-64 CPU.

# core's resourcePath() looks in <prefix>/share/skillbench.
install(DIRECTORY ${SKILLBENCH_RESOURCE_DIR}/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/skillbench
        PATTERN "*.qrc" EXCLUDE)
if(SKILLBENCH_BUILD_GUI)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/skillbench.desktop
            DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${SKILLBENCH_RESOURCE_DIR}/icons/skillbench.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/io.skillbench.Skillbench.metainfo.xml
            DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()

if(SKILLBENCH_NATIVE)
    message(STATUS "packaging: SKILLBENCH_NATIVE is ON, a package built now runs only on CPUs "
                   "like this one")
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME skillbench)
set(CPACK_PACKAGE_VENDOR "The skillbench developers")
set(CPACK_PACKAGE_CONTACT "skillbench developers <skillbench@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Workbench for robot learning from demonstration")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# The package installs where the binaries were told to look (SKILLBENCH_INSTALL_RESOURCE_DIR).
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# Debian's long description; CPack puts the summary above it as the synopsis and indents it.
set(CPACK_PACKAGE_DESCRIPTION
    "skillbench loads unlabeled robot demonstrations, discovers the skills in them
with VQ-CNMP models trained in background threads, lets the user label each
skill and assembles plans from the labeled skills. It ships the Qt desktop
application skillbench and the command-line tool skillbench-cli.")
# Library dependencies come from dpkg-shlibdeps; the SVG plugin is loaded at run time (icons),
# so no linker dependency reveals it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(SKILLBENCH_BUILD_GUI)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
endif()

include(CPack)
