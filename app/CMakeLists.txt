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
)
target_include_directories(gaitswarm-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm-cli PRIVATE gaitswarm_core gaitswarm_warnings)
target_compile_definitions(gaitswarm-cli PRIVATE GAITSWARM_VERSION="${PROJECT_VERSION}")

# gaitswarm-render: a walk drawn to a PNG (Qt Gui, offscreen), until the designer window exists.
qt_add_executable(gaitswarm-render render/main.cpp)
target_link_libraries(gaitswarm-render PRIVATE gaitswarm_widgets gaitswarm_warnings)
