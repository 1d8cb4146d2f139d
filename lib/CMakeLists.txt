# Each subfolder is one library; its sources (its own subfolders' too) are picked up by name.
function(add_project_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  # Compiled 8 files to a unit: their headers (Eigen, Boost) parsed once.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# Command-line plumbing shared by the tools: options, '-' for stdin/stdout,
# atomic output files, one-line error reports.
add_project_library(cli)
target_link_libraries(cli PUBLIC snns_formats Boost::program_options)

# SNNS nets (feed-forward, Elman, Jordan): the model, forward passes, learning, init and update functions.
add_project_library(nets)
target_link_libraries(nets PUBLIC snns_formats Eigen3::Eigen Threads::Threads)

# The quadruped: robot description, ODE simulation, gait, IK, controllers.
add_project_library(robot)
target_link_libraries(robot PUBLIC PkgConfig::ODE Eigen3::Eigen Boost::boost Threads::Threads)

# Closed-loop gait control: the trained net as a controller, the shared walk
# options, trials with disturbances, phase-aligned comparison, trajectories.
add_project_library(control)
target_link_libraries(control PUBLIC robot nets stats ${CMAKE_DL_LIBS})

# Exporting a trained net: C source and ONNX. The C header carries the plugin
# entry table's definition (export/export_entry.h) as text.
add_project_library(export)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/export/export_entry.h EXPORT_ENTRY_TEXT)
file(WRITE ${PROJECT_BINARY_DIR}/generated/export_entry_text.h.in
     "#pragma once\n// Made by lib/CMakeLists.txt from lib/export/export_entry.h.\ninline constexpr const char* kExportEntryText = R\"entry(@EXPORT_ENTRY_TEXT@)entry\";\n")
configure_file(${PROJECT_BINARY_DIR}/generated/export_entry_text.h.in ${PROJECT_BINARY_DIR}/generated/export_entry_text.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export/export_entry.h)
target_link_libraries(export PUBLIC nets snns_formats onnx)

# Survival statistics (Wilson intervals, Fisher exact tests) and the
# survival table of a walk sweep.
add_project_library(stats)
target_link_libraries(stats PUBLIC snns_formats Boost::boost)

# snns-batch: SNNS's batch language (batchman): lexer, parser, interpreter,
# and its SNNS calls over nets.
add_project_library(batch)
target_link_libraries(batch PUBLIC nets snns_formats cli)
