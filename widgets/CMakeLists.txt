# The designer's reusable widgets (biped view, swarm overlay, plots) arrive with the GUI issue.
# They will form the `gaitswarm_widgets` library, linking core plus Qt6::Widgets and QCustomPlotQt6.
