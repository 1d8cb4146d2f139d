# ONNX Runtime for the export tests: the npm package onnxruntime-node, whose
# CPU runtime ships inside the package (--ignore-scripts: its install script
# fetches GPU extras that cannot be had), in the build folder. Installed once
# per build folder; without npm, or when the install fails, the tests that
# need it skip with a message.
set(ORT_DIR ${PROJECT_BINARY_DIR}/onnxruntime)
set(ORT_STAMP ${ORT_DIR}/node_modules/onnxruntime-node/package.json)
find_program(NPM npm)
if(NPM)
  add_custom_command(OUTPUT ${ORT_STAMP}
    COMMAND ${CMAKE_COMMAND} -DNPM=${NPM} -DDIR=${ORT_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/npm_install.cmake
    COMMENT "npm install onnxruntime-node (for the ONNX export tests)"
    VERBATIM)
  add_custom_target(onnxruntime-node DEPENDS ${ORT_STAMP})
else()
  message(WARNING "npm not found: the ONNX Runtime tests will skip (bash .ci/deps.sh installs npm)")
  add_custom_target(onnxruntime-node)
endif()
