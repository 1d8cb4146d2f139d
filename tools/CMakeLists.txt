# One thin main per tool: tools/NAME.cpp becomes the executable NAME. Tools
# named ode-* drive the robot simulation and link the robot library too.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE cli elman snns_formats)
  if(tool MATCHES "^ode-")
    target_link_libraries(${tool} PRIVATE control robot)
  endif()
  install(TARGETS ${tool} RUNTIME DESTINATION bin)
endforeach()
