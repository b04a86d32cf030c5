#pragma once
// The range a plot's value axis shows: the data's, padded, never empty.

#include "qcustomplotinclude.h"

#include <QVector>

#include <initializer_list>

namespace gs {

/// Range of the finite values of several vectors, widened to hold `extra` and padded by `padFraction` of the span
/// each side; never empty ([-1, 1] without a finite value, at least 1 either side of a single value).
QCPRange paddedRange(std::initializer_list<const QVector<double>*> data, std::initializer_list<double> extra = {},
                     double padFraction = 0.06);

}  // namespace gs
