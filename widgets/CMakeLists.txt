# gaitswarm_widgets: drawing and (with the designer issue) the widgets. Links core plus Qt's Gui.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
qt_add_library(gaitswarm_widgets STATIC
    bipedpainter.h bipedpainter.cpp
)
target_include_directories(gaitswarm_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm_widgets PUBLIC gaitswarm_core Qt6::Gui PRIVATE gaitswarm_warnings)
