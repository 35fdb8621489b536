# The fuzz targets (fuzz/README.md), one per input the project parses itself
# and one end to end, listed in fuzz_targets.inc.
# - With DYNCOMIC_FUZZ (Clang): a libFuzzer executable fuzz_NAME each;
#   `cmake --build B --target fuzz` builds them all without the command
#   line, the tests or the benchmarks.
# - In the ordinary build with tests: fuzz_replay, every target's entry
#   point without libFuzzer, and a test per target replaying its corpus
#   (fuzz/corpus/NAME: the seeds and every input a campaign found a bug with).
file(STRINGS fuzz_targets.inc target_lines REGEX "^DYNCOMIC_FUZZ_TARGET")
set(targets)
foreach(line IN LISTS target_lines)
  string(REGEX REPLACE "^DYNCOMIC_FUZZ_TARGET\\(([a-z_]+)\\).*" "\\1" name "${line}")
  list(APPEND targets ${name})
endforeach()

# The stages each target needs, so that the readers' targets link as soon
# as their stage is built.
set(stages_bvh dyncomic::motion)
set(stages_npy dyncomic::motion)
set(stages_npz dyncomic::motion)
set(stages_poses_json dyncomic::motion)
set(stages_skeleton_json dyncomic::motion)
set(stages_assimp dyncomic::motion)
set(stages_layout dyncomic::layout)
set(stages_template dyncomic::layout)
set(stages_length dyncomic::page)
set(stages_notes dyncomic::notes)
set(stages_manifest dyncomic::catalog)
set(stages_cut dyncomic::compose)
set(stages_comic dyncomic::pipeline)

if(DYNCOMIC_FUZZ)
  add_custom_target(fuzz)
  foreach(name IN LISTS targets)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${stages_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${name} PRIVATE DYNCOMIC_FUZZ_DATA="${PROJECT_SOURCE_DIR}")
    add_dependencies(fuzz fuzz_${name})
  endforeach()
elseif(DYNCOMIC_BUILD_TESTS)
  set(sources replay_main.cpp)
  foreach(name IN LISTS targets)
    list(APPEND sources fuzz_${name}.cpp)
    set_source_files_properties(fuzz_${name}.cpp PROPERTIES COMPILE_DEFINITIONS
                                "LLVMFuzzerTestOneInput=fuzz_${name}_one_input")
  endforeach()
  add_executable(fuzz_replay ${sources})
  target_link_libraries(fuzz_replay PRIVATE dyncomic::pipeline)
  target_compile_definitions(fuzz_replay PRIVATE DYNCOMIC_FUZZ_DATA="${PROJECT_SOURCE_DIR}")
  foreach(name IN LISTS targets)
    add_test(NAME fuzz_corpus_${name}
             COMMAND fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endforeach()
endif()
