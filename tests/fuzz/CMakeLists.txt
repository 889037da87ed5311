# libFuzzer targets for uwx's input readers (UWX_FUZZ=ON, clang; scripts/fuzz builds and runs them
# with seed corpora, tests/fuzz/README.md). The targets link uwx_fuzz_readers: lib/'s sources, as
# uwx_core's, without the solvers (the stages' instantiations and the run loop, which no reader
# calls and which take most of the build), so that a CI run builds in a few minutes. A reader that
# starts to need one of them fails to link here.
file(GLOB_RECURSE UWX_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/*.cpp)
list(FILTER UWX_FUZZ_LIB_SOURCES EXCLUDE REGEX
     "/lib/stage/((bubble_stage|shock_stage|stage_adapter)_[123]d|simulation|stage)\\.cpp$")
add_library(uwx_fuzz_readers STATIC ${UWX_FUZZ_LIB_SOURCES})
target_link_libraries(uwx_fuzz_readers PUBLIC $<TARGET_PROPERTY:uwx_core,LINK_LIBRARIES>)
target_include_directories(uwx_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/lib
                                                   ${PROJECT_BINARY_DIR}/lib/generated)
target_include_directories(uwx_fuzz_readers SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(uwx_fuzz_readers PUBLIC ${HDF5_DEFINITIONS}
                           PRIVATE UWX_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
add_dependencies(uwx_fuzz_readers uwx_git_version)

# fuzz_checkpoint_bytes (raw bytes through HDF5's parser) is built but run by hand only
# (scripts/fuzz --raw-hdf5): HDF5 1.10.8 itself fails on corrupt files within seconds (README.md).
set(UWX_FUZZ_TARGETS fuzz_case_reader fuzz_checkpoint_bytes fuzz_checkpoint_content
                     fuzz_transition_reader)
foreach(t ${UWX_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE uwx_fuzz_readers)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  # Every input that once crashed, hung or leaked: tests/fuzz/regressions/<target>/, each file run
  # once through the target (no fuzzing). The content target's inputs write well-formed files,
  # on which an allocation of an impossible size is uwx's: ASan reports it
  # (allocator_may_return_null=0); the bytes target lets HDF5's malloc of one return NULL.
  set(asan allocator_may_return_null=1)
  if(t STREQUAL fuzz_checkpoint_content)
    set(asan allocator_may_return_null=0)
  endif()
  add_test(NAME fuzz.${t}.regressions
           COMMAND ${CMAKE_COMMAND} -DTARGET=$<TARGET_FILE:${t}>
                   -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
                   -DLSAN_SUPP=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp -DASAN=${asan}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_regressions.cmake)
  set_tests_properties(fuzz.${t}.regressions PROPERTIES LABELS fuzz)
endforeach()
# The seed checkpoints the content target's recipes are applied to (UWX_FUZZ_CHECKPOINT_SEEDS
# overrides).
target_compile_definitions(
  fuzz_checkpoint_content
  PRIVATE UWX_FUZZ_CHECKPOINT_SEEDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/checkpoints")
add_custom_target(uwx_fuzz DEPENDS ${UWX_FUZZ_TARGETS})
