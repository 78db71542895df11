#pragma once
// The one spelling of units in the names of table columns and JSON keys: name_UNIT, the unit a
// suffix from the list below (SI, "per" for a quotient, digits for powers, "_" between factors:
// kg_per_m3, m_per_s2, N_s_per_m); a dimensionless quantity has no suffix (fill_ratio,
// loss_factor, particles). Statistics and intervals go before the unit: name_sd_UNIT,
// name_low_UNIT, name_high_UNIT (dimensionless: name_sd, name_low, name_high).
#include <span>
#include <string>
#include <string_view>

namespace pdamp::io {

// Every unit a name may end in.
std::span<const std::string_view> unit_suffixes();

// The unit a column or key name ends in ("" for a dimensionless name).
std::string_view unit_of(std::string_view name);

// "" when `name` follows the convention; otherwise what is wrong with it (a unit spelled another
// way, "_1" for a dimensionless quantity, a unit that is not the last part of the name).
std::string name_problem(std::string_view name);

}  // namespace pdamp::io

namespace pdamp::io {

// The name of a statistic or an interval bound of a figure: marked("peak_reduction_dB", "sd") is
// "peak_reduction_sd_dB"; marked("loss_factor", "low") is "loss_factor_low".
std::string marked(std::string_view name, std::string_view marker);

// A quantity's name with its unit: with_unit("density", "kg_per_m3") is "density_kg_per_m3",
// with_unit("fill_ratio", "") is "fill_ratio".
std::string with_unit(std::string_view name, std::string_view unit);

}  // namespace pdamp::io
