#pragma once
// Plots drawn by matplotlib. The plotting script is written into the result folder (so a user
// can edit and re-run it) and run with the first python3 that has matplotlib
// (/usr/bin/python3 first: Debian's python3-matplotlib belongs to the system Python).
#include <string>

namespace pdamp::io {

// The python3 to use, or "" when none has matplotlib.
std::string find_plot_python();

// damper.csv -> damper.png and damper.svg (dissipated power and effective mass against frequency, per
// amplitude and fill seed; error bars from the power's standard error; unsettled points open).
// Returns false (after a warning on stderr) when no python with matplotlib is found.
bool plot_damper(const std::string& folder, bool quiet);

// Runs a plotting script (text) saved as `script_name` in `folder`; false when it cannot.
bool run_plot_script(const std::string& folder, const std::string& script_name, const std::string& script, bool quiet);

}  // namespace pdamp::io
