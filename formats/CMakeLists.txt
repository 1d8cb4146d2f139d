# SNNS file readers and writers: no knowledge of training or robots.
file(GLOB FORMATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snns_formats STATIC ${FORMATS_SOURCES})
target_include_directories(snns_formats PUBLIC ${PROJECT_SOURCE_DIR})
# Compiled 8 files to a unit, as lib/'s libraries.
set_target_properties(snns_formats PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
