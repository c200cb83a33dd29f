#pragma once

// The ensemble's CSV files (variability.md §4): the variant table, the load-duration curve and
// the time bands; RFC 4180, numbers as in the time series (model.md §8), null as an empty field.

#include "variability/ensemble.h"

#include <string>

namespace lpg::io {

//! One row per variant: "variant", the record keys, "error".
std::string ensembleTableCsv(const var::Ensemble& e);
//! "fraction,p5_kW,p50_kW,p95_kW": the ensemble load-duration curve.
std::string ensembleLdcCsv(const var::Ensemble& e);
//! "t_start_s,p5_kW,p50_kW,p95_kW": the time bands.
std::string ensembleBandsCsv(const var::Ensemble& e);

} // namespace lpg::io
