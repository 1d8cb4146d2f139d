# One thin main per tool: tools/NAME.cpp becomes the executable NAME. Tools
# named ode-* drive the robot simulation and link the robot library too;
# survival-table links the statistics.
include(GNUInstallDirs)

# The NAME line of each tool's man page; the rest comes from its --help.
set(MAN_NAME_snns-fmt "print SNNS network and pattern files exactly as SNNS 4.3 saves them")
set(MAN_NAME_elman-net "create an untrained Elman or Jordan net as SNNS's BigNet panel does")
set(MAN_NAME_snns-train "train an SNNS net (feed-forward, Elman, Jordan) exactly as SNNS 4.3 does")
set(MAN_NAME_snns-test "apply an SNNS net to patterns: SNNS's errors and result file")
set(MAN_NAME_elman-train "train an SNNS net exactly as SNNS 4.3 does (snns-train under its earlier name)")
set(MAN_NAME_elman-test "apply an SNNS net to patterns (snns-test under its earlier name)")
set(MAN_NAME_elman-export "export a trained Elman or Jordan net as C source or as an ONNX model")
set(MAN_NAME_ode-teacher "walk the ODE quadruped with the half-ellipse gait and write training patterns")
set(MAN_NAME_ode-runner "walk the ODE quadruped with a trained net, closed loop, and measure the walk")
set(MAN_NAME_snns-batch "run SNNS batch programs (batchman's language) over this toolchain's engine")
set(MAN_NAME_sweep-merge "one table from the parts of a walk sweep, in the manifest's order")
set(MAN_NAME_tsv-select "cells of a TSV table by column name, picked rows, mean, SD and t interval")
set(MAN_NAME_survival-table "survival of a walk sweep per method and disturbance: Wilson intervals, Fisher exact tests")

find_program(HELP2MAN help2man)
if(NOT HELP2MAN)
  message(WARNING "help2man not found: no man pages (bash .ci/deps.sh installs it)")
endif()

function(add_tool tool src)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE cli nets snns_formats)
  if(tool STREQUAL "elman-export")
    target_link_libraries(${tool} PRIVATE export)
  endif()
  if(tool MATCHES "^(snns|elman)-train$")
    # What a training run hands back to the tool (tools/train/training_hooks.h).
    target_sources(${tool} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/train/training_hooks.cpp)
  endif()
  if(tool STREQUAL "snns-batch")
    target_link_libraries(${tool} PRIVATE batch)
  endif()
  if(tool MATCHES "^(survival-table|tsv-select|sweep-merge)$")
    target_link_libraries(${tool} PRIVATE stats)
  endif()
  if(tool MATCHES "^ode-")
    # The walk options both ode-* tools share (tools/walk/walk_options.h).
    target_sources(${tool} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/walk/walk_options.cpp)
    target_link_libraries(${tool} PRIVATE control robot)
  endif()
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(HELP2MAN)
    if(NOT DEFINED MAN_NAME_${tool})
      message(FATAL_ERROR "tools/CMakeLists.txt: no MAN_NAME_${tool} line for the man page")
    endif()
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${tool}.1)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
      COMMAND ${HELP2MAN} --no-info --section=1 --name=${MAN_NAME_${tool}} --output=${page} $<TARGET_FILE:${tool}>
      DEPENDS ${tool}
      COMMENT "man page of ${tool}"
      VERBATIM)
    add_custom_target(${tool}-man ALL DEPENDS ${page})
    install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endfunction()

file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_tool(${tool} ${src})
endforeach()
# The Elman tools' earlier names: the same programs (they read their name
# from argv[0]), so every elman-train/elman-test command line keeps working.
add_tool(elman-train ${CMAKE_CURRENT_SOURCE_DIR}/snns-train.cpp)
add_tool(elman-test ${CMAKE_CURRENT_SOURCE_DIR}/snns-test.cpp)
