# Fuzz targets for every reader of outside data. The targets themselves are plain functions
# (fuzz_targets.cpp); the unit test replays the seed corpora and the regression corpus through
# them in every build, and with SKILLBENCH_FUZZ (clang) each also becomes a libFuzzer program
# fuzz_<name>, which scripts/fuzz runs.
add_library(skillbench_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(skillbench_fuzz_targets PUBLIC skillbench_core)
target_include_directories(skillbench_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(skillbench_fuzz_targets PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

sb_add_gtest(test_fuzz_corpus unit skillbench_fuzz_targets fuzz_corpus_test.cpp)

if(SKILLBENCH_FUZZ)
    set(names csv json_demo npy hdf5 project scene checkpoint report labels ground_truth
              pose_map plan keyframes goal vlm_answer llm_plan)
    foreach(name ${names})
        add_executable(fuzz_${name} fuzz_main.cpp)
        target_link_libraries(fuzz_${name} PRIVATE skillbench_fuzz_targets)
        target_compile_definitions(fuzz_${name} PRIVATE SKILLBENCH_FUZZ_TARGET="${name}")
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
        set_target_properties(fuzz_${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    endforeach()
    add_custom_target(fuzz_targets)
    list(TRANSFORM names PREPEND fuzz_)
    add_dependencies(fuzz_targets ${names})
endif()
