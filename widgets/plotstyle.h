#pragma once
// Colours and palette handling shared by the designer's plots (ConvergencePlot, GaitPlots, TorquePlot).
//
// Axes, grids, tick labels and the plot background come from the widget's palette (Base and Text), so a plot is
// readable in light and dark themes alike. Series colours are fixed mid-luminance hues that read on white and on
// a near-black background: each keeps a contrast of at least 2.5:1 against both (checked in tst_plots).

#include <QColor>
#include <QPalette>

class QCustomPlot;

namespace gs::plotstyle {

// Series colours (the same meaning in every plot).
inline const QColor kLeft{37, 115, 235};     ///< left leg, and the convergence curve
inline const QColor kRight{230, 105, 20};    ///< right leg, and restart markers
inline const QColor kCom{22, 150, 80};       ///< centre of mass (achieved, its margin)
inline const QColor kZmp{150, 70, 220};      ///< zero-moment point (achieved, its margin)
inline const QColor kTorque{205, 45, 130};   ///< stance-ankle torque
inline const QColor kProblem{225, 35, 35};   ///< frames that did not converge or are unstable (drawn translucent)
inline const QColor kSupport{40, 170, 110};  ///< support polygon band (drawn translucent)

/// `a` moved toward `b` by t in [0, 1] (per channel, alpha included).
QColor mix(const QColor& a, const QColor& b, double t);
/// The plot background: the palette's Base.
QColor background(const QPalette& palette);
/// Text, axes and tick labels: the palette's Text.
QColor foreground(const QPalette& palette);
/// Reference curves (dashed): between text and background, readable on both themes.
QColor reference(const QPalette& palette);
/// Whether the palette's background is dark (a dark theme).
bool isDark(const QPalette& palette);
/// `colour` made translucent for a shaded band: `alphaOnLight` on a light background, about twice that on a dark
/// one (the same tint reads much fainter over a near-black background).
QColor tint(const QColor& colour, const QPalette& palette, int alphaOnLight);
/// WCAG contrast ratio of two opaque colours (1 to 21).
double contrast(const QColor& a, const QColor& b);

/// Background, every axis of every axis rect (base pen, ticks, labels, grid, zero line) and every legend of
/// `plot`, from `palette`. Series pens are the caller's.
void applyPalette(QCustomPlot& plot, const QPalette& palette);

}  // namespace gs::plotstyle
