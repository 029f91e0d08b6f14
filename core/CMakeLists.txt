# skillbench_core: plain C++20, no Qt. Every .cpp under core/ belongs to it.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(skillbench_core STATIC ${core_sources})
target_include_directories(skillbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(skillbench_core PUBLIC
    EIGEN_DONT_PARALLELIZE
    SKILLBENCH_SOURCE_RESOURCE_DIR="${SKILLBENCH_RESOURCE_DIR}"
    SKILLBENCH_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/skillbench")
target_link_libraries(skillbench_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fcl
                                             Threads::Threads)

# core/robot: URDF through urdfdom, meshes through assimp.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
target_include_directories(skillbench_core PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(skillbench_core PUBLIC ${urdfdom_LIBRARIES} assimp::assimp)

# core/render: headless snapshots through OSMesa, opened at run time with dlopen (never linked,
# so its gl* symbols cannot take the place of the GUI's libGL ones; DESIGN.md, pitfalls), images
# through OpenCV (Debian ships only the split -dev packages, no CMake config).
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(opencv_libraries)
foreach(module core imgproc imgcodecs)
    find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
    list(APPEND opencv_libraries ${OPENCV_${module}_LIBRARY})
endforeach()
target_include_directories(skillbench_core SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR})
target_link_libraries(skillbench_core PUBLIC ${opencv_libraries} ${CMAKE_DL_LIBS})

# core/data: robomimic HDF5 through libhdf5 (Debian's serial build, found by pkg-config: CMake's
# FindHDF5 wants the C language, which this project does not enable).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_link_libraries(skillbench_core PUBLIC PkgConfig::HDF5)

# core/vlm: HTTP through libcurl.
find_package(CURL REQUIRED)
target_link_libraries(skillbench_core PUBLIC CURL::libcurl)
