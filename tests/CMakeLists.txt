# Qt Test suites, one executable each, run by CTest under the offscreen platform.
# Core suites link only gaitswarm_core (and Qt Test).
# Labels (run a group alone with `ctest --test-dir build -L NAME`):
#   fast  in-process suites of the core, each well under 5 s: the edit-compile-test loop
#   cli   suites that run the built programs (gaitswarm-cli, gaitswarm-render) as a user would
#   gui   suites that draw or drive widgets (offscreen)
#   slow  suites that take more than 5 s

function(gaitswarm_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "${name}: give it LABELS (fast, cli, gui or slow)")
  endif()
  foreach(_label IN LISTS T_LABELS)
    if(NOT _label MATCHES "^(fast|cli|gui|slow)$")
      message(FATAL_ERROR "${name}: unknown label ${_label} (fast, cli, gui or slow)")
    endif()
  endforeach()
  qt_add_executable(${name} ${name}.cpp ${T_SOURCES})
  target_link_libraries(${name} PRIVATE gaitswarm_core Qt6::Test gaitswarm_warnings ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE GAITSWARM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(GAITSWARM_SANITIZE)  # timing bounds: instrumented code runs several times slower (tst_designer)
    target_compile_definitions(${name} PRIVATE GAITSWARM_SANITIZED=1)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS "${T_LABELS}" TIMEOUT 600)
endfunction()

gaitswarm_test(tst_kinematics LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_pso LABELS fast)
gaitswarm_test(tst_localsearch LABELS fast)
gaitswarm_test(tst_ik LABELS fast SOURCES support/analyticik.h support/twolinkchain.h)
gaitswarm_test(tst_solverapi LABELS fast SOURCES support/analyticik.h support/twolinkchain.h)
gaitswarm_test(tst_scale LABELS fast)
gaitswarm_test(tst_reach LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_jobs LABELS fast)
gaitswarm_test(tst_robotfile LABELS fast)
gaitswarm_test(tst_gait LABELS fast SOURCES support/bipedfk.h)
gaitswarm_test(tst_allocations LABELS fast)
gaitswarm_test(tst_gaitfile LABELS fast SOURCES support/testfiles.h)
gaitswarm_test(tst_keyframes LABELS fast SOURCES support/walkhash.h)
gaitswarm_test(tst_fileio LABELS fast SOURCES support/testfiles.h)
gaitswarm_test(tst_sim LABELS fast SOURCES support/simwalks.h)
gaitswarm_test(tst_tune LABELS slow)
gaitswarm_test(tst_simverdict LABELS fast SOURCES support/simwalks.h)
gaitswarm_test(tst_simrobust LABELS slow)
# About 5 s (twelve walks in two engines): slow.
gaitswarm_test(tst_simmujoco LABELS slow SOURCES support/simwalks.h)
# The robustness suite again in MuJoCo's sagittal world (the same source, the engine chosen by a definition).
qt_add_executable(tst_simrobust_mujoco tst_simrobust.cpp)
target_link_libraries(tst_simrobust_mujoco PRIVATE gaitswarm_core Qt6::Test gaitswarm_warnings)
target_include_directories(tst_simrobust_mujoco PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tst_simrobust_mujoco PRIVATE GAITSWARM_SIM_MUJOCO=1)
add_test(NAME tst_simrobust_mujoco COMMAND tst_simrobust_mujoco)
set_tests_properties(tst_simrobust_mujoco PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS slow TIMEOUT 600)
# The URDF import; the suite composes the URDF's own forward kinematics from urdfdom's model, so it links urdfdom.
gaitswarm_test(tst_urdf LABELS fast LIBS PkgConfig::URDFDOM)
gaitswarm_test(tst_urdfhonest LABELS fast)
gaitswarm_test(tst_protocols LABELS fast)
gaitswarm_test(tst_streamer LABELS slow SOURCES support/pty.h support/fakeservo.h support/linktest.h support/streambench.h LIBS util)
gaitswarm_test(tst_streamer_safety LABELS slow SOURCES support/pty.h support/fakeservo.h support/linktest.h support/streambench.h LIBS util)
gaitswarm_test(tst_cli LABELS cli SOURCES support/clilink.h support/clirun.h support/fakeservo.h support/pty.h LIBS util)
add_dependencies(tst_cli gaitswarm-cli)
target_compile_definitions(tst_cli PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>")
gaitswarm_test(tst_urdfcli LABELS cli)
add_dependencies(tst_urdfcli gaitswarm-cli)
target_compile_definitions(tst_urdfcli PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>")

# The rule "core/ includes nothing from QtGui or QtWidgets", checked on the sources themselves.
add_test(NAME core_has_no_gui
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_no_gui.cmake)
set_tests_properties(core_has_no_gui PROPERTIES LABELS fast)
# The layers of core/CMakeLists.txt's folder table, held on the includes (the linker holds the calls).
string(REPLACE ";" "|" _layers "${GAITSWARM_CORE_FOLDERS}")
add_test(NAME core_layers
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DLAYERS=${_layers}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.cmake)
set_tests_properties(core_layers PROPERTIES LABELS fast)
# What the programs print goes through app/terminal (a control character from input shown escaped).
add_test(NAME app_prints_through_terminal
         COMMAND ${CMAKE_COMMAND} -DAPP_DIR=${PROJECT_SOURCE_DIR}/app
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_app_prints_through_terminal.cmake)
set_tests_properties(app_prints_through_terminal PROPERTIES LABELS fast)

# The renderer links the widgets library (Qt Gui), so its suite does too.
gaitswarm_test(tst_render LABELS cli gui LIBS gaitswarm_widgets)
add_dependencies(tst_render gaitswarm-render)
target_compile_definitions(tst_render PRIVATE GAITSWARM_RENDER="$<TARGET_FILE:gaitswarm-render>")

# The designer window, driven with real widgets and mouse events (offscreen), and its executable.
gaitswarm_test(tst_designer LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_designer)
add_dependencies(tst_designer gaitswarm gaitswarm-cli)
target_compile_definitions(tst_designer PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>"
                                                GAITSWARM_DESIGNER="$<TARGET_FILE:gaitswarm>")
# Results with provenance: jobs held in flight while the user edits, and 200 random interleavings.
gaitswarm_test(tst_provenance LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_designer)
# Undo as actions: field, keyframe and joint-limit commands, gestures, 1000 random edits undone and redone.
gaitswarm_test(tst_undo LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_widgets)
gaitswarm_test(tst_projectmodel LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_widgets)
# The window's layout at 1366x768 and 1920x1080, per mode (offscreen).
gaitswarm_test(tst_layout LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_designer)
# The window as a person uses it: the pose drawn and the status, Undo with a focused box, readable numbers and names.
gaitswarm_test(tst_window LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_designer)

# `cmake --install` into a DESTDIR: the files land and the installed CLI runs.
add_test(NAME install_into_destdir
         COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${CMAKE_BINARY_DIR}/destdir-test
                 ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DDEST=${CMAKE_BINARY_DIR}/destdir-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_into_destdir PROPERTIES LABELS cli)
# The designer's robot panel on a real pseudo-terminal.
gaitswarm_test(tst_linkpanel LABELS gui SOURCES support/pty.h support/fakeservo.h support/designerparts.h LIBS gaitswarm_designer util)
# File > Import URDF...'s dialog, real widgets offscreen.
gaitswarm_test(tst_urdfdialog LABELS gui LIBS gaitswarm_widgets)
# The designer's plots (QCustomPlot) as real widgets, once at the normal scale and once at a device pixel ratio of 2.
gaitswarm_test(tst_plots LABELS gui SOURCES support/plotsupport.h LIBS gaitswarm_widgets)
add_test(NAME tst_plots_dpr2 COMMAND tst_plots)
set_tests_properties(tst_plots_dpr2 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2" LABELS gui
                     TIMEOUT 600)
gaitswarm_test(tst_torqueplot LABELS gui SOURCES support/plotsupport.h LIBS gaitswarm_widgets)
add_test(NAME tst_torqueplot_dpr2 COMMAND tst_torqueplot)
set_tests_properties(tst_torqueplot_dpr2 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2" LABELS
                     gui)

# Suites that measure real time on serial links (periods, latencies) run alone, never beside another suite.
set_tests_properties(tst_streamer tst_cli tst_linkpanel PROPERTIES RUN_SERIAL TRUE)
# Hostile inputs and a failing machine against both programs (devices, FIFOs, outputs over inputs, full disk,
# size limits, read-only and vanished folders, SIGKILL, Ctrl-C).
gaitswarm_test(tst_hostile LABELS cli slow SOURCES support/testfiles.h)
add_dependencies(tst_hostile gaitswarm-cli gaitswarm-render gaitswarm)
target_compile_definitions(tst_hostile PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>"
                                               GAITSWARM_DESIGNER="$<TARGET_FILE:gaitswarm>"
                                               GAITSWARM_RENDER="$<TARGET_FILE:gaitswarm-render>")

# 200 seeded random valid projects, each walk checked by an independent FK, its report recomputed, its files read back.
gaitswarm_test(tst_randomwalks LABELS slow SOURCES support/bipedfk.h)

# The exporter (docs/export.md): the formats' values against the dry run; the Arduino sketch compiled on the host
# against stand-ins of the Arduino core (tests/export-support) and run with a fake clock; with Debian's AVR
# toolchain, the built-in walk's sketches compiled for the Uno and the Mega and their size measured.
gaitswarm_test(tst_export LABELS fast SOURCES export-support/exportsupport.h)
gaitswarm_test(tst_exportsketch LABELS fast SOURCES export-support/exportsupport.h)
target_compile_definitions(tst_exportsketch PRIVATE GAITSWARM_HOST_CXX="${CMAKE_CXX_COMPILER}"
                                                    GAITSWARM_EXPORT_SUPPORT="${CMAKE_CURRENT_SOURCE_DIR}/export-support")
gaitswarm_test(tst_exportavr LABELS slow SOURCES export-support/exportsupport.h)
gaitswarm_test(tst_exportpython LABELS fast SOURCES export-support/exportsupport.h)
target_compile_definitions(tst_exportpython PRIVATE
                           GAITSWARM_EXPORT_SUPPORT="${CMAKE_CURRENT_SOURCE_DIR}/export-support")
# Names are data: hostile names through every generated format, held against the plain names' program; then the
# host compiler, Python and the Maestro interpreter on the same programs.
gaitswarm_test(tst_names LABELS fast SOURCES support/codeoracle.h)
gaitswarm_test(tst_exportnames LABELS slow SOURCES support/codeoracle.h export-support/maestrointerpreter.h)
target_compile_definitions(tst_exportnames PRIVATE GAITSWARM_HOST_CXX="${CMAKE_CXX_COMPILER}"
                                                   GAITSWARM_EXPORT_SUPPORT="${CMAKE_CURRENT_SOURCE_DIR}/export-support")
gaitswarm_test(tst_exportcli LABELS cli SOURCES export-support/exportsupport.h support/clirun.h)
add_dependencies(tst_exportcli gaitswarm-cli)
target_compile_definitions(tst_exportcli PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>")
# File > Export for the controller… (widgets/exportdialog), driven offscreen.
gaitswarm_test(tst_exportdialog LABELS gui SOURCES export-support/exportsupport.h LIBS gaitswarm_designer)
# `gaitswarm-cli tune` end to end (each run a few short walks in physics).
gaitswarm_test(tst_tunecli LABELS cli SOURCES support/clirun.h)
add_dependencies(tst_tunecli gaitswarm-cli)
target_compile_definitions(tst_tunecli PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>")
# The tuning dialog, driven with real widgets (offscreen); each run a few short walks in physics.
gaitswarm_test(tst_tunedialog LABELS gui SOURCES support/designerparts.h LIBS gaitswarm_widgets)
