#pragma once
/// \file sweep_grid.hpp
/// The value lists of a sweep as the front ends take them (`bulkshift sweep --omega`,
/// `--amplitude`; bulkshift-gui's sweep page): "LO:HI:STEP" (LO, LO + STEP, ... up to HI,
/// as the decimal numbers they stand for when written in plain decimal form, so "2.3:6.5:0.2"
/// and the list "2.3,2.5,2.7,..." give the same doubles) or a list "V,V,...".
#include <string>
#include <vector>

namespace bulkshift::assess {

/// Parses `text` for the option named `option` (e.g. "omega"); values must be > 0, or >= 0
/// with allowZero. Throws core::InputError with the path "--<option>" and the reason, e.g.
/// "--omega: expected LO:HI:STEP with HI >= LO and STEP > 0, got \"5:4:1\"".
std::vector<double> parseSweepGrid(const std::string& option, const std::string& text, bool allowZero);

}  // namespace bulkshift::assess
