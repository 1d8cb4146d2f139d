# libFuzzer targets: tests/fuzz/NAME_fuzz.cpp becomes NAME_fuzz. Configure with
# CXX=clang++ -DFUZZ=ON; run them as docs/development.md says, with corpus/NAME and
# snns.dict. tests/CMakeLists.txt replays the same sources on the kept corpus
# in ordinary builds (replay_main.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FUZZ=ON needs clang++ (CXX=clang++)")
endif()
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE cli nets snns_formats batch)
endforeach()
