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
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS "${T_LABELS}" TIMEOUT 600)
endfunction()

gaitswarm_test(tst_kinematics LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_pso LABELS fast)
gaitswarm_test(tst_ik LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_solverapi LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_scale LABELS fast)
gaitswarm_test(tst_reach LABELS fast SOURCES support/analyticik.h)
gaitswarm_test(tst_jobs LABELS fast)
gaitswarm_test(tst_robotfile LABELS fast)
gaitswarm_test(tst_gait LABELS fast SOURCES support/bipedfk.h)
gaitswarm_test(tst_allocations LABELS fast)
gaitswarm_test(tst_gaitfile LABELS fast)
gaitswarm_test(tst_sim LABELS fast)
gaitswarm_test(tst_protocols LABELS fast)
gaitswarm_test(tst_streamer LABELS slow SOURCES support/pty.h support/fakeservo.h LIBS util)
gaitswarm_test(tst_cli LABELS cli SOURCES support/clilink.h support/fakeservo.h support/pty.h LIBS util)
add_dependencies(tst_cli gaitswarm-cli)
target_compile_definitions(tst_cli PRIVATE GAITSWARM_CLI="$<TARGET_FILE:gaitswarm-cli>")

# The rule "core/ includes nothing from QtGui or QtWidgets", checked on the sources themselves.
add_test(NAME core_has_no_gui
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_no_gui.cmake)
set_tests_properties(core_has_no_gui PROPERTIES LABELS fast)

# The renderer links the widgets library (Qt Gui), so its suite does too.
gaitswarm_test(tst_render LABELS cli gui LIBS gaitswarm_widgets)
add_dependencies(tst_render gaitswarm-render)
target_compile_definitions(tst_render PRIVATE GAITSWARM_RENDER="$<TARGET_FILE:gaitswarm-render>")
