#pragma once
// The figures of a solution table (Moco's layout: `/forceset/<m>/activation`,
// `/forceset/<m>/normalized_tendon_force`, controls `/forceset/<m>` and `/forceset/<actuator>`),
// all over the solution's own time (s), so small multiples share one time axis:
//   - per muscle, activation a_m(t) (solid) and excitation e_m(t) (dashed), dimensionless;
//     muscles ordered so that `<name>_r` and `<name>_l` sit side by side (`paired`);
//   - per muscle with a tendon state, the normalised tendon force F_T/F_max (dimensionless);
//   - one figure of the coordinates' values `/jointset/<joint>/<coordinate>/value` (rad or m;
//     prescribed in an inverse solution, the result of a `solve`), lines styled as below;
//   - one figure of the other actuators' controls (reserves and residuals; dimensionless, the
//     actuator's force is control × optimal force), solid and dashed alternating (and swapped
//     after each run through the 10-colour palette) so that no two lines look alike and they
//     stay distinguishable in greyscale.
#include <string>
#include <vector>

#include "io/table.hpp"
#include "verify/svg_plot.hpp"

namespace musco {

struct ReportFigure {
  std::string section;  ///< "activations", "tendon-forces", "coordinates", "actuators", …
  std::string pairKey;  ///< the muscle name without `_r`/`_l`: figures of one pair share it
  PlotFigure figure;
};

/// Throws InputError naming the file when the table has no `/forceset/` column at all.
std::vector<ReportFigure> makeSolutionFigures(const Table& solution);

/// The figures of an outputs table (`musco inverse --outputs`), over its own time (s):
///   - per muscle, the normalised fiber length l_M/l_opt (dimensionless; section
///     "fiber-lengths", paired as above);
///   - per balanced coordinate, the net generalized force τ_net (what muscles and actuators
///     must supply, solid), the actuation of every actuator whose name ends in `_<coordinate>`
///     (its reserve or residual, dashed red) and what the muscles supply, τ_net − Σ actuation −
///     residual (solid blue), in N·m (rotational) or N (translational); section "moments";
///   - one figure of every coordinate's force-balance residual (section "residuals");
///   - of a `musco track --outputs` table: one figure of the actuators' forces control × optimal
///     force (N·m or N; section "actuator-forces"), when there are no net forces to share them
///     out, and one of every coordinate's tracking error q − q_ref (rad or m; section
///     "tracking-errors").
/// Throws InputError naming the file when it has none of the muscle, net-force or
/// tracking-error columns.
std::vector<ReportFigure> makeOutputsFigures(const Table& outputs);

}  // namespace musco
