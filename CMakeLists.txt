cmake_minimum_required(VERSION 3.25)
project(GaitSwarm VERSION 0.1.0 DESCRIPTION "Biped gait designer: IK-PSO inverse kinematics" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITSWARM_BUILD_TESTS "Build the Qt Test suites" ON)
option(GAITSWARM_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark; KDL and pagmo2 for the peers)" OFF)
option(GAITSWARM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts)" OFF)
option(GAITSWARM_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

if(GAITSWARM_SANITIZE)
  # Every target of this tree, so a report in core/ found through a test or the CLI stops the run (RELIABILITY.md).
  # -O1: a third less build time than -O3 for the second tree CI builds, and the usual level for ASan reports.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent Test)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
qt_standard_project_setup()

# Warnings for our own targets only (target-scoped, never CMAKE_CXX_FLAGS).
add_library(gaitswarm_warnings INTERFACE)
target_compile_options(gaitswarm_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(GAITSWARM_FUZZ)
  # A tree of its own (RELIABILITY.md): the core and the libFuzzer targets only, all instrumented for coverage and
  # checked by ASan and UBSan.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAITSWARM_FUZZ needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(GAITSWARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITSWARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installing: the three programs, the desktop entry and the icon (GNUInstallDirs paths); `cpack -G DEB` builds a
# Debian package that depends on Debian's Qt 6 runtime packages.
include(GNUInstallDirs)
install(TARGETS gaitswarm gaitswarm-cli gaitswarm-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES resources/gaitswarm.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/gaitswarm.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME gaitswarm)
set(CPACK_PACKAGE_VENDOR "GaitSwarm")
set(CPACK_PACKAGE_CONTACT "GaitSwarm developers <gaitswarm@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Biped gait designer: IK-PSO inverse kinematics, walk generation, servo streaming")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libqt6core6 (>= 6.4), libqt6gui6 (>= 6.4), libqt6widgets6 (>= 6.4), libqt6printsupport6 (>= 6.4), libqt6serialport6 (>= 6.4), libqt6concurrent6 (>= 6.4), qt6-qpa-plugins, libqcustomplot2.1-qt6, libbox2d2, libmujoco2.2.2, liburdfdom-model3.0")
include(CPack)
