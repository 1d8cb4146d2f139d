# cmake -DNPM=npm -DDIR=folder -P npm_install.cmake: installs onnxruntime-node
# (the version the tests were written against) into DIR; a failure is a
# warning (the tests then skip), not a failed build.
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${NPM} install --ignore-scripts --no-audit --no-fund --prefix ${DIR} onnxruntime-node@1.31.1
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(WARNING "npm install onnxruntime-node failed (${status}): the ONNX Runtime tests will skip")
endif()
