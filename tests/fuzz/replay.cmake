# Included from tests/CMakeLists.txt: each libFuzzer target NAME_fuzz.cpp is
# linked with replay_main.cpp into NAME_fuzz_replay, and the CTest test
# fuzz_replay_NAME (label unit) runs it on corpus/NAME and on ${SHARED_DIR}'s
# SNNS files, so kept crash inputs stay regressions in ordinary and
# sanitizer builds.
file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*_fuzz.cpp)
foreach(src ${FUZZ_TARGETS})
  get_filename_component(target ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" corpus ${target})
  add_executable(${target}_replay ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp ${src})
  target_link_libraries(${target}_replay PRIVATE cli nets snns_formats batch)
  add_test(NAME fuzz_replay_${corpus}
           COMMAND ${target}_replay ${CMAKE_CURRENT_LIST_DIR}/corpus/${corpus} ${SHARED_DIR})
  set_tests_properties(fuzz_replay_${corpus} PROPERTIES LABELS unit)
endforeach()
