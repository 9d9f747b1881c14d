#pragma once
// The figures of a verification (issue 6, `--plots DIR`), as SVG files (svg_plot.hpp):
//   activation_<muscle>.svg     a_m(t): the solution at the grid points (markers), the CVODES
//                               and IDAS replays (lines), for every muscle
//   tendon_force_<muscle>.svg   F̃T_m(t) = F_T/Fmax the same way (rigid-tendon muscles too:
//                               their value follows from a and the path, see muscle_replay.hpp)
//   drift.svg                   with a forward simulation: q_e(t) − q_ref,e(t) of every
//                               balanced coordinate, in degrees for rotational and cm for
//                               translational ones, so the 1° and 1 cm thresholds are both the
//                               dashed lines at ±1
// at the report's grid times (s). A replay that did not run is left out; NaN (after an
// integration failure) is skipped. <muscle> is the muscle's name with every character outside
// [A-Za-z0-9._-] replaced by '_'. Each file is written atomically.
#include <string>
#include <vector>

#include "verify/svg_plot.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct VerifyReport;
struct ForwardReport;

/// Creates `dir` (and its parents) when missing. Throws InputError when it names a file or
/// cannot be created.
MUSCO_VERIFY_API void createPlotDirectory(const std::string& dir);

/// Figures of muscle `m` (index into report.muscleNames).
MUSCO_VERIFY_API PlotFigure makeActivationFigure(const VerifyReport& report, size_t m);
MUSCO_VERIFY_API PlotFigure makeTendonForceFigure(const VerifyReport& report, size_t m);
/// Series: one per coordinate (forward.coordinateNames order), then +1 and −1 thresholds.
MUSCO_VERIFY_API PlotFigure makeDriftFigure(const ForwardReport& forward);

/// Writes drift.svg (makeDriftFigure) into `dir` (created when missing); returns its path.
MUSCO_VERIFY_API std::string writeDriftPlot(const std::string& dir, const ForwardReport& forward);

/// `name` made safe for a file name (see above).
MUSCO_VERIFY_API std::string toPlotFileStem(const std::string& name);

/// Writes every figure into `dir` (created when missing); `forward` may be null (no
/// drift.svg). Returns the paths written, in order: activation and tendon force per muscle,
/// then drift.svg.
MUSCO_VERIFY_API std::vector<std::string> writeVerifyPlots(const std::string& dir,
                                                           const VerifyReport& report,
                                                           const ForwardReport* forward);

}  // namespace musco
