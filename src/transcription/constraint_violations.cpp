#include "transcription/constraint_violations.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace musco {

std::vector<ConstraintViolation> findConstraintViolations(const Transcription& transcription,
                                                          const Eigen::VectorXd& x,
                                                          double tolerance, int maxGroups) {
  const int m = transcription.numConstraints();
  std::vector<double> g(m), lower(m), upper(m);
  Transcription::Workspace ws = transcription.createWorkspace();
  transcription.calcConstraints(ws, x.data(), g.data());
  transcription.getConstraintBounds(lower.data(), upper.data());
  const NlpLayout& layout = transcription.getLayout();
  const std::vector<double>& times = transcription.gridTimes();
  std::map<std::string, ConstraintViolation> groups;
  for (int row = 0; row < m; ++row) {
    const double outside = std::max(lower[row] - g[row], g[row] - upper[row]);
    if (!(outside > tolerance)) continue;  // NaN counts as outside
    const NlpLayout::ConstraintRow where = layout.describeConstraintRow(row);
    double t0 = times.front(), t1 = times.back();
    if (where.grid >= 0) {
      t0 = t1 = times[where.grid];
    } else if (where.interval >= 1) {
      t0 = times[layout.gridOfInterval(where.interval, 0)];
      t1 = times[layout.gridOfInterval(where.interval, layout.pointsPerInterval())];
    }
    auto [it, added] = groups.try_emplace(where.what);
    ConstraintViolation& v = it->second;
    if (added) {
      v.what = where.what;
      v.t0 = t0;
      v.t1 = t1;
    }
    v.worst = std::isnan(outside) ? outside : std::max(v.worst, outside);
    ++v.rows;
    v.t0 = std::min(v.t0, t0);
    v.t1 = std::max(v.t1, t1);
  }
  std::vector<ConstraintViolation> out;
  for (auto& [name, v] : groups) out.push_back(v);
  std::sort(out.begin(), out.end(), [](const ConstraintViolation& a, const ConstraintViolation& b) {
    return a.worst > b.worst || (std::isnan(a.worst) && !std::isnan(b.worst));
  });
  if (static_cast<int>(out.size()) > maxGroups) out.resize(maxGroups);
  return out;
}

}  // namespace musco
