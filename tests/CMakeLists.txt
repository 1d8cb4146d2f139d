include(GoogleTest)

# Where the shared reference material lives (SNNS corpus and goldens). Tests
# that need it skip with a visible message when it is absent.
set(SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder with snns/, snns-corpus/, golden/, robot/")

add_library(test_support STATIC support/test_support.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC GTest::gtest)
target_compile_definitions(test_support PUBLIC
  SHARED_DIR="${SHARED_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TOOLS_DIR="${PROJECT_BINARY_DIR}/tools"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# add_suite(DIR LABEL LIBS lib... TOOLS tool...): tests/DIR/*.cpp become the
# test program DIR_tests, its tests get the CTest label LABEL.
function(add_suite dir label)
  cmake_parse_arguments(SUITE "WHOLE" "" "LIBS;TOOLS" ${ARGN})
  # .ci/run's sanitizer build runs only these labels: the others are not built.
  if(SANITIZE AND NOT label MATCHES "^(unit|interop)$")
    return()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${dir}_tests ${sources})
  target_link_libraries(${dir}_tests PRIVATE test_support ${SUITE_LIBS} GTest::gtest_main)
  # GoogleTest's header is a second of every test file's compile time (two
  # under the sanitizers): parsed once per suite, and the suite's files
  # compiled 8 to a unit (their helpers' names must differ across files).
  target_precompile_headers(${dir}_tests PRIVATE <gtest/gtest.h> <string> <vector>)
  set_target_properties(${dir}_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  foreach(tool ${SUITE_TOOLS})
    if(TARGET ${tool})
      add_dependencies(${dir}_tests ${tool})
    endif()
  endforeach()
  # One CTest test for the whole program: its tests share one costly set-up,
  # or (sanitizers) each process start, slow under ASan, is paid once.
  if(SUITE_WHOLE OR SANITIZE)
    add_test(NAME ${dir} COMMAND ${dir}_tests)
    set_tests_properties(${dir} PROPERTIES LABELS ${label})
  else()
    gtest_discover_tests(${dir}_tests PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# unit: small cases written in the tests themselves.
# interop: compares with SNNS's own output in ../shared, read at run time.
# sim: physics runs of a few simulated seconds.
add_suite(cli unit LIBS cli TOOLS snns-fmt ode-teacher ode-runner elman-net elman-train elman-test elman-export snns-batch)
add_suite(formats unit LIBS snns_formats cli TOOLS snns-fmt)
add_suite(formats_interop interop LIBS snns_formats cli TOOLS snns-fmt)
add_suite(nets unit LIBS nets cli TOOLS elman-net elman-train elman-test)
add_suite(nets_interop interop LIBS nets cli TOOLS elman-net elman-train elman-test)
add_suite(batch unit LIBS batch cli TOOLS snns-batch)
add_suite(batch_interop interop LIBS batch cli TOOLS snns-batch elman-train)
add_suite(robot unit LIBS robot nets cli TOOLS ode-teacher ode-runner)
add_suite(robot_sim sim LIBS robot nets cli TOOLS ode-teacher ode-runner)
add_suite(control unit LIBS control TOOLS ode-runner)
add_suite(control_sim sim LIBS control TOOLS ode-runner ode-teacher elman-net elman-train)
# elman-export: the C export against our forward pass (compiled by gcc and
# clang at test time), the ONNX export in ONNX Runtime (onnxruntime-node from
# npm, installed into the build folder by cmake/onnxruntime.cmake), and the
# exported C as ode-runner's plugin.
include(${PROJECT_SOURCE_DIR}/cmake/onnxruntime.cmake)
add_library(export_test_support STATIC export_support/onnx_model.cpp)
target_link_libraries(export_test_support PUBLIC test_support nets onnx)
target_compile_definitions(export_test_support PUBLIC ORT_DIR="${ORT_DIR}")
add_suite(export unit LIBS export_test_support TOOLS elman-export elman-net elman-test)
add_suite(export_interop interop LIBS export_test_support TOOLS elman-export elman-test ode-teacher ode-runner)
foreach(suite export_tests export_interop_tests)
  add_dependencies(${suite} onnxruntime-node)
endforeach()
# pipeline: samples/paper.sh --reduced end to end, and its pictures.
add_suite(pipeline pipeline WHOLE TOOLS ode-teacher elman-net elman-train elman-test ode-runner elman-export
          survival-table tsv-select sweep-merge)
add_suite(viewer sim WHOLE TOOLS ode-runner tsv-select)
# pipeline: samples/beyond.sh --reduced end to end (issue 13's experiment).
add_suite(beyond pipeline WHOLE LIBS snns_formats TOOLS ode-teacher elman-net elman-train ode-runner snns-fmt survival-table
          sweep-merge)
# pipeline: samples/terrain.sh --reduced end to end (issue 23's experiment).
add_suite(terrain pipeline WHOLE LIBS snns_formats TOOLS ode-teacher elman-net elman-train ode-runner snns-fmt
          survival-table sweep-merge)
# unit: Wilson intervals, Fisher exact tests and survival-table.
add_suite(stats unit LIBS stats TOOLS survival-table tsv-select)
# unit: sweep-merge on parts the tests write.
add_suite(sweep unit TOOLS sweep-merge)
# cluster: a small sweep through GNU parallel over ssh and a Slurm job array,
# each with daemons the test starts itself (skipped where they cannot start).
add_suite(cluster cluster TOOLS ode-runner elman-net survival-table sweep-merge)
# unit: the fuzz targets replayed on their kept corpus (tests/fuzz/replay.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay.cmake)

# portable: the training suites once more on valgrind's CPU, which reports
# no AVX-512, so the AVX2/SSE paths that CPUs without it run are tested on
# this one too.
find_program(VALGRIND valgrind)
if(VALGRIND AND TARGET nets_tests)
  add_test(NAME nets_without_avx512
           COMMAND ${VALGRIND} --tool=none -q $<TARGET_FILE:nets_tests> --gtest_filter=Recurrence*:BatchEngine*:Reference*:PatternLanes*:RpropSteps*)
  add_test(NAME nets_interop_without_avx512
           COMMAND ${VALGRIND} --tool=none -q --trace-children=yes $<TARGET_FILE:nets_interop_tests>
                   --gtest_filter=*GoldenTrain*)
  set_tests_properties(nets_without_avx512 nets_interop_without_avx512 PROPERTIES LABELS portable)
  # The longest test of all (about 80 s): started first, so that a parallel
  # ctest (-j) runs the rest beside it instead of waiting for it at the end.
  set_tests_properties(nets_interop_without_avx512 PROPERTIES COST 1000)
endif()
# The next longest, the end-to-end runs, right after it.
foreach(whole pipeline beyond terrain viewer)
  if(TEST ${whole})
    set_tests_properties(${whole} PROPERTIES COST 500)
  endif()
endforeach()
