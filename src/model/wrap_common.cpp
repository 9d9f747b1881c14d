#include "model/wrap_common.hpp"

#include "common/error.hpp"

namespace musco {

WrapQuadrant parseWrapQuadrant(const std::string& text, const std::string& file,
                               const std::string& element) {
  WrapQuadrant q;
  if (text == "all" || text == "All" || text == "ALL" || text == "Unassigned" || text.empty())
    return q;
  std::string s = text;
  int sign = 1;
  if (s.size() == 2 && (s[0] == '+' || s[0] == '-')) {
    sign = s[0] == '-' ? -1 : 1;
    s = s.substr(1);
  }
  if (s.size() == 1) {
    const char c = s[0];
    int axis = -1;
    if (c == 'x' || c == 'X') axis = 0;
    if (c == 'y' || c == 'Y') axis = 1;
    if (c == 'z' || c == 'Z') axis = 2;
    if (axis >= 0) {
      q.constrained = true;
      q.axis = axis;
      q.sign = sign;
      return q;
    }
  }
  throw InputError(file, element,
                   "quadrant '" + text +
                       "' is not one of x, +x, -x, y, +y, -y, z, +z, -z (either "
                       "case) or all");
}

}  // namespace musco
