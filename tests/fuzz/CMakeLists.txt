# Robustness: seeded mutants of the inputs a user hands over, through the
# readers that take them. Without WALLSLAM_FUZZ each target is a plain
# program that runs its seed corpus and a fixed number of mutants (part of
# the suite); with WALLSLAM_FUZZ (clang) it is a libFuzzer binary, which
# `make fuzz` runs for FUZZ_SECONDS each.
add_library(wallslam_mutator STATIC mutator.cpp)
target_include_directories(wallslam_mutator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# One mutant per call, for scripts/mutants.sh.
add_executable(wallslam_mutate mutate_main.cpp)
target_link_libraries(wallslam_mutate PRIVATE wallslam_mutator)

set(FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(FUZZ_MUTANTS 300 CACHE STRING "Mutants per fuzz target in the test suite")

# MRPT's SENA log, unpacked and cut, seeds the rawlog fuzzer with the
# actions/sensory-frames format (it is not copied into the tree).
set(SENA_RAWLOG "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog")
set(GENERATED_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus_rawlog)
file(MAKE_DIRECTORY ${GENERATED_CORPUS})
file(COPY ${FUZZ_CORPUS}/rawlog/ DESTINATION ${GENERATED_CORPUS})
if(EXISTS "${SENA_RAWLOG}")
  execute_process(COMMAND sh -c "gzip -dc \"$0\" | head -c 12000 > \"$1\"" "${SENA_RAWLOG}" "${GENERATED_CORPUS}/sena_head.rawlog")
endif()

function(wallslam_fuzz_target name)
  cmake_parse_arguments(F "TEXT" "CORPUS" "LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(WALLSLAM_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE standalone_main.cpp)
    target_link_libraries(fuzz_${name} PRIVATE wallslam_mutator)
    set(text_flag "")
    if(F_TEXT)
      set(text_flag --text)
    endif()
    add_test(NAME fuzz_${name}_mutants COMMAND fuzz_${name} ${F_CORPUS} --mutants ${FUZZ_MUTANTS} ${text_flag})
    set_tests_properties(fuzz_${name}_mutants PROPERTIES TIMEOUT 600 LABELS fuzz)
  endif()
endfunction()

wallslam_fuzz_target(rawlog CORPUS ${GENERATED_CORPUS} LIBS wallslam::mrpt)
wallslam_fuzz_target(carmen TEXT CORPUS ${FUZZ_CORPUS}/carmen LIBS wallslam::carmen)
wallslam_fuzz_target(pipeline TEXT CORPUS ${FUZZ_CORPUS}/pipeline LIBS wallslam::core)
wallslam_fuzz_target(world TEXT CORPUS ${FUZZ_CORPUS}/world LIBS wallslam::world)
wallslam_fuzz_target(tum TEXT CORPUS ${FUZZ_CORPUS}/tum LIBS wallslam::core)
