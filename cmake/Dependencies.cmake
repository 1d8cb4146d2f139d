# Every dependency comes from a Debian package; a missing one stops the
# configure step with the name of the package to install.
find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config'")
endif()

pkg_check_modules(ODE QUIET IMPORTED_TARGET ode)
if(NOT ODE_FOUND)
  message(FATAL_ERROR "ODE not found: install the Debian package 'libode-dev'")
endif()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen not found: install the Debian package 'libeigen3-dev'")
endif()

find_package(Boost 1.70 QUIET COMPONENTS program_options)
if(NOT Boost_FOUND)
  message(FATAL_ERROR "Boost.Program_options not found: install the Debian package 'libboost-program-options-dev'")
endif()

find_package(Threads REQUIRED)

if(BUILD_TESTING)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found: install the Debian package 'libgtest-dev'")
  endif()
endif()

# ONNX export: ONNX 1.12's generated protobuf classes and its checker.
find_package(Protobuf QUIET)
find_package(ONNX QUIET)
if(NOT Protobuf_FOUND OR NOT ONNX_FOUND)
  message(FATAL_ERROR "ONNX or protobuf not found: install the Debian packages 'libonnx-dev' and 'libprotobuf-dev'")
endif()
