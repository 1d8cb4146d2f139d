# Benchmarks: built with the project, run on demand (never by CTest).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cli nets robot snns_formats)
endforeach()
# teacher_bench --robustness-table runs the table's script with this build's tools.
target_compile_definitions(teacher_bench PRIVATE BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                 TOOLS_DIR="$<TARGET_FILE_DIR:ode-runner>")
