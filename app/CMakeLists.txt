# What the three programs print goes through one terminal device that shows control characters from input escaped.
qt_add_library(gaitswarm_terminal STATIC terminal/terminal.h terminal/terminal.cpp)
target_include_directories(gaitswarm_terminal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm_terminal PUBLIC Qt6::Core PRIVATE gaitswarm_warnings)

# gaitswarm-cli: the headless face of the core.
qt_add_executable(gaitswarm-cli
    cli/main.cpp
    cli/clioptions.h cli/clioptions.cpp
    cli/fieldoptions.h cli/fieldoptions.cpp
    cli/fieldscommand.h cli/fieldscommand.cpp
    cli/solvecommand.h cli/solvecommand.cpp
    cli/interrupt.h cli/interrupt.cpp
    cli/gaitcommand.h cli/gaitcommand.cpp
    cli/linkoptions.h cli/linkoptions.cpp
    cli/streamcommand.h cli/streamcommand.cpp
    cli/portscommand.h cli/portscommand.cpp
    cli/capturecommand.h cli/capturecommand.cpp
    cli/simulatecommand.h cli/simulatecommand.cpp
    cli/exportcommand.h cli/exportcommand.cpp
    cli/importurdfcommand.h cli/importurdfcommand.cpp
    cli/projectoptions.h cli/projectoptions.cpp
    cli/tunecommand.h cli/tunecommand.cpp
)
target_include_directories(gaitswarm-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm-cli PRIVATE gaitswarm_core gaitswarm_terminal gaitswarm_warnings)
target_compile_definitions(gaitswarm-cli PRIVATE GAITSWARM_VERSION="${PROJECT_VERSION}")

# gaitswarm-render: a walk drawn to a PNG (Qt Gui, offscreen), for scripts; the designer draws its window itself.
qt_add_executable(gaitswarm-render render/main.cpp)
target_link_libraries(gaitswarm-render PRIVATE gaitswarm_widgets gaitswarm_terminal gaitswarm_warnings)

# gaitswarm: the designer window. Its main window is a small library of its own so that the tests drive the real
# window (and its command line and screenshot harness); the executable is main.cpp.
qt_add_library(gaitswarm_designer STATIC
    designer/mainwindow.h designer/mainwindow.cpp designer/mainwindow_files.cpp designer/mainwindow_layout.cpp
    designer/mainwindow_sync.cpp
    designer/designeroptions.h designer/designeroptions.cpp designer/screenshotter.h designer/screenshotter.cpp
)
target_include_directories(gaitswarm_designer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/designer)
target_link_libraries(gaitswarm_designer PUBLIC gaitswarm_widgets gaitswarm_terminal PRIVATE gaitswarm_warnings)
qt_add_resources(gaitswarm_designer "gaitswarm_icons" PREFIX "/gaitswarm" BASE "${PROJECT_SOURCE_DIR}/resources"
                 FILES "${PROJECT_SOURCE_DIR}/resources/icons/gaitswarm.svg")

qt_add_executable(gaitswarm designer/main.cpp)
target_link_libraries(gaitswarm PRIVATE gaitswarm_designer gaitswarm_warnings)
target_compile_definitions(gaitswarm PRIVATE GAITSWARM_VERSION="${PROJECT_VERSION}")
