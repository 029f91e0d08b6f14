# core/: plain C++20, no Qt. One static library per module (skillbench_<module>, every .cpp of
# core/<module>/), each linking only the modules and third-party libraries it uses. The modules
# come in pipeline order and a module includes only modules before it (docs/architecture.md;
# scripts/check-module-order fails the tests otherwise):
#   util → data → sim → robot → project → model → discovery → render → vlm → plan → eval
# skillbench_core links them all, for programs that use the whole pipeline (the CLI, the GUI).
function(sb_core_module name)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
    add_library(skillbench_${name} STATIC ${sources})
    sb_precompile(skillbench_${name} core)
    foreach(dependency ${ARGN})
        if(TARGET skillbench_${dependency})
            target_link_libraries(skillbench_${name} PUBLIC skillbench_${dependency})
        else()
            target_link_libraries(skillbench_${name} PUBLIC ${dependency})
        endif()
    endforeach()
endfunction()

sb_core_module(util Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(skillbench_util PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(skillbench_util PUBLIC
    EIGEN_DONT_PARALLELIZE
    SKILLBENCH_SOURCE_RESOURCE_DIR="${SKILLBENCH_RESOURCE_DIR}"
    SKILLBENCH_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/skillbench")
target_compile_definitions(skillbench_util PRIVATE SKILLBENCH_VERSION="${PROJECT_VERSION}")

# data: robomimic HDF5 through libhdf5 (Debian's serial build, found by pkg-config: CMake's
# FindHDF5 wants the C language, which this project does not enable).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
sb_core_module(data util PkgConfig::HDF5)

# sim: collision checks through FCL.
sb_core_module(sim data util fcl)

# robot: URDF through urdfdom, meshes through assimp.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
sb_core_module(robot sim util ${urdfdom_LIBRARIES} assimp::assimp)
target_include_directories(skillbench_robot PRIVATE ${urdfdom_INCLUDE_DIRS})

sb_core_module(project data sim util)
sb_core_module(model data util)
sb_core_module(discovery data model project util)

# render: headless snapshots through OSMesa, opened at run time with dlopen (never linked, so
# its gl* symbols cannot take the place of the GUI's libGL ones; docs/architecture.md, platform
# pitfalls), images through OpenCV (Debian ships only the split -dev packages, no CMake config),
# files through libpng and libjpeg: OpenCV's imgcodecs pulls in GDAL and ~120 more libraries,
# 0.1 s at every program start (image_codec.h). Tests may still read images with it
# (sb_opencv_imgcodecs).
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(sb_opencv INTERFACE)
target_include_directories(sb_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
foreach(module core imgproc imgcodecs)
    find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
endforeach()
target_link_libraries(sb_opencv INTERFACE ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY})
add_library(sb_opencv_imgcodecs INTERFACE)
target_link_libraries(sb_opencv_imgcodecs INTERFACE sb_opencv ${OPENCV_imgcodecs_LIBRARY})
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
sb_core_module(render data discovery model robot sim util sb_opencv PNG::PNG JPEG::JPEG
               ${CMAKE_DL_LIBS})

# vlm: HTTP through libcurl.
find_package(CURL REQUIRED)
sb_core_module(vlm project render robot sim util sb_opencv CURL::libcurl)

sb_core_module(plan discovery model project render robot sim util vlm sb_opencv)

# eval: the evaluation harness behind the eval-* commands.
sb_core_module(eval data discovery model plan project render robot sim util)

add_library(skillbench_core INTERFACE)
target_link_libraries(skillbench_core INTERFACE skillbench_eval)
