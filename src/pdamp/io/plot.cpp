#include "pdamp/io/plot.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "pdamp/io/atomic_file.hpp"

namespace pdamp::io {

namespace {
const char* kDamperPlot = R"PY(# Plots of an isolated-damper study, from damper.csv in this folder; PNG and SVG. Edit and re-run:
#   python3 plot_damper.py [FOLDER]
# damper: the dissipated power (log) and the effective mass over the particle mass against the
# drive frequency, one curve per drive amplitude (or per peak acceleration when the sweep holds
# that fixed) and fill seed; error bars: the block-to-block standard error of the power; points
# not settled (settled = 0) as open markers.
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

folder = sys.argv[1] if len(sys.argv) > 1 else "."
rows = list(csv.DictReader(open(os.path.join(folder, "damper.csv"))))
plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "legend.fontsize": 8, "svg.hashsalt": "pdamp", "svg.fonttype": "none"})
amps = {float(r["amplitude_m"]) for r in rows}
accs = {float("%.6g" % float(r["peak_acceleration_m_per_s2"])) for r in rows}
by_acc = len(accs) < len(amps)
seeds = sorted({r.get("fill_seed", "") for r in rows}, key=lambda s: int(s) if s.isdigit() else 0)
curves = {}
for r in rows:
    key = float("%.6g" % float(r["peak_acceleration_m_per_s2"])) if by_acc else float(r["amplitude_m"])
    curves.setdefault((key, r.get("fill_seed", "")), []).append(r)
name = (lambda k: f"{k / 9.81:.3g} g peak") if by_acc else (lambda k: f"{k * 1e3:.3g} mm amplitude")
label = lambda k, s: name(k) + (f", seed {s}" if len(seeds) > 1 else "")
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
for (a, seed), rs in sorted(curves.items()):
    rs.sort(key=lambda r: float(r["frequency_Hz"]))
    f = [float(r["frequency_Hz"]) for r in rs]
    p = [float(r["dissipated_power_W"]) * 1e3 for r in rs]
    e = [float(r.get("dissipated_power_standard_error_W", "0") or 0) * 1e3 for r in rs]
    line = ax1.errorbar(f, p, yerr=[[min(x, 0.999 * y) for x, y in zip(e, p)], e], fmt="-", capsize=2,
                        label=label(a, seed))[0]
    m = [float(r["effective_mass_ratio"]) for r in rs]
    ax2.plot(f, m, "-", color=line.get_color())
    for r, x, y1, y2 in zip(rs, f, p, m):
        fill = line.get_color() if r.get("settled", "1") == "1" else "white"
        ax1.plot(x, y1, "o", ms=4, color=line.get_color(), mfc=fill)
        ax2.plot(x, y2, "o", ms=4, color=line.get_color(), mfc=fill)
ax1.set_ylabel("dissipated power [mW]")
ax1.set_yscale("log")
ax1.grid(True, which="both", alpha=0.3)
handles, labels = ax1.get_legend_handles_labels()
handles.append(Line2D([], [], ls="", marker="o", color="0.3", mfc="white"))
labels.append("not settled")
ax1.legend(handles, labels)
ax2.axhline(1.0, color="0.5", lw=0.8, ls="--")
ax2.set_ylabel("effective mass / particle mass [-]")
ax2.set_xlabel("drive frequency [Hz]")
ax2.grid(True, alpha=0.3)
ax1.set_title("Isolated particle damper: " + (", ".join(f"{a * 1e3:.3g} mm" for a in sorted(amps)) + " drive amplitude"
              if not by_acc else ", ".join(f"{a / 9.81:.3g} g" for a in sorted(accs)) + " peak acceleration"))
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(os.path.join(folder, f"damper.{ext}"), dpi=130)
)PY";
}  // namespace

std::string find_plot_python() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = fmt::format("{} -c 'import matplotlib' >/dev/null 2>&1", py);
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

bool run_plot_script(const std::string& folder, const std::string& name, const std::string& script, bool quiet) {
  write_file_atomic(folder + "/" + name, script);
  const std::string py = find_plot_python();
  if (py.empty()) {
    if (!quiet) std::fprintf(stderr, "pdamp: warning: no python3 with matplotlib found; plot skipped (run %s/%s later)\n",
                             folder.c_str(), name.c_str());
    return false;
  }
  const std::string cmd = fmt::format("{} '{}/{}' '{}'", py, folder, name, folder);
  if (std::system(cmd.c_str()) != 0) {
    if (!quiet) std::fprintf(stderr, "pdamp: warning: plotting failed (%s)\n", cmd.c_str());
    return false;
  }
  return true;
}

bool plot_damper(const std::string& folder, bool quiet) {
  return run_plot_script(folder, "plot_damper.py", kDamperPlot, quiet);
}

}  // namespace pdamp::io
