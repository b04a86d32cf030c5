# gaitswarm_widgets: the designer's reusable widgets, its project model and its controllers (no main()): the robot
# view, the parameter panels, the joint-limit model, the timeline, the quality report, the plots, the robot link panel, the undo
# commands, the settings; and the drawing the renderer shares. Links core plus Qt's Gui and Widgets, and
# QCustomPlot for the plots. QCustomPlotQt6's config does not find Qt itself: Widgets and PrintSupport are listed
# here (its link interface names Qt6::PrintSupport). The tests link it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
qt_add_library(gaitswarm_widgets STATIC
    bipedpainter.h bipedpainter.cpp
    projectmodel.h projectmodel.cpp
    ikcontroller.h ikcontroller.cpp
    walkcontroller.h walkcontroller.cpp
    undocommands.h undocommands.cpp gesture.h
    projectfield.h projectfield.cpp
    robotview.h robotview.cpp robotview_paint.cpp
    fieldform.h fieldform.cpp
    projectpanel.h projectpanel.cpp
    jointlimitsmodel.h jointlimitsmodel.cpp
    timeline.h timeline.cpp
    qualitypanel.h qualitypanel.cpp
    settings.h settings.cpp
    robotlinkpanel.h robotlinkpanel.cpp
    exportdialog.h exportdialog.cpp
    keyframepanel.h keyframepanel.cpp
    torqueplot.h torqueplot.cpp
    plotrefresh.h plotrefresh.cpp
    qcustomplotinclude.h
    plotstyle.h plotstyle.cpp
    plotrange.h plotrange.cpp
    convergenceplot.h convergenceplot.cpp
    gaitcurves.h gaitcurves.cpp
    gaitplots.h gaitplots.cpp
    tunewalkview.h tunewalkview.cpp
    tunedialog.h tunedialog.cpp
    pngfile.h pngfile.cpp
    plaintext.h plaintext.cpp
    urdfpreview.h urdfpreview.cpp
    urdfimportdialog.h urdfimportdialog.cpp
    reporttable.h reporttable.cpp
)
target_include_directories(gaitswarm_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm_widgets
    PUBLIC gaitswarm_core Qt6::Gui Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
    PRIVATE gaitswarm_warnings)
