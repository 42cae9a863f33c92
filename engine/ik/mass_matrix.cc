#include "ik/mass_matrix.h"

namespace shaker::ik {

namespace {

// Second moment of a subtree about point o, and its first moment about o.
Mat3 second_about(const SubtreeMoments& s, const Vec3& o) {
  return s.second - glm::outerProduct(s.first, o) - glm::outerProduct(o, s.first) +
         s.mass * glm::outerProduct(o, o);
}

// Integral of rho (a × u) · (b × u) = a^T (tr(S) I − S) b for the second moment S of u.
double angular_quad(const Mat3& s, const Vec3& a, const Vec3& b) {
  const double tr = s[0][0] + s[1][1] + s[2][2];
  return tr * glm::dot(a, b) - glm::dot(a, s * b);
}

int dof_bodypart(const CharacterModel& m, int dof) {
  int b = 0;
  while (b + 1 < m.bodypart_count() && m.first_dof(b + 1) <= dof) ++b;
  return b;
}

bool is_ancestor_or_self(const CharacterModel& m, int ancestor, int b) {
  for (; b >= 0; b = m.bodypart(b).parent)
    if (b == ancestor) return true;
  return false;
}

}  // namespace

namespace {

// M_dd for the DOFs of bodypart b that `live` accepts.
template <class Live>
void bodypart_diagonal(const Kinematics& kin, int b, std::span<double> out, Live live) {
  const CharacterModel& m = kin.model();
  const SubtreeMoments& st = kin.subtree(b);
  const int first = m.first_dof(b), count = dof_count(m.bodypart(b).joint.type);
  Mat3 s(0.0);
  bool have = false;
  for (int d = first; d < first + count; ++d) {
    if (!live(d)) continue;
    const DofAxis& a = kin.axis(d);
    if (a.translation) {
      out[d] = st.mass * glm::dot(a.axis, a.axis);
      continue;
    }
    if (!have) s = second_about(st, a.origin), have = true;
    out[d] = angular_quad(s, a.axis, a.axis);
  }
}

}  // namespace

void diagonal_mass_matrix(const Kinematics& kin, std::span<double> out) {
  for (int b = 0; b < kin.model().bodypart_count(); ++b)
    bodypart_diagonal(kin, b, out, [](int) { return true; });
}

void diagonal_mass_matrix(const Kinematics& kin, std::span<double> out,
                          std::span<const int> columns) {
  for (int b = 0; b < kin.model().bodypart_count(); ++b)
    bodypart_diagonal(kin, b, out, [&](int d) { return columns[d] >= 0; });
}

void full_mass_matrix(const Kinematics& kin, Eigen::Ref<Eigen::MatrixXd> out) {
  const CharacterModel& m = kin.model();
  const int n = m.dof_count();
  out.setZero();
  for (int s = 0; s < n; ++s) {
    const int bs = dof_bodypart(m, s);
    const SubtreeMoments& st = kin.subtree(bs);
    const DofAxis& as = kin.axis(s);
    const Mat3 sig = second_about(st, as.origin);
    const Vec3 f = st.first - st.mass * as.origin;  // first moment about o_s
    // Pairs (r, s) with r's bodypart an ancestor of (or equal to) s's: the overlap is s's subtree.
    for (int r = 0; r <= s; ++r) {
      const int br = dof_bodypart(m, r);
      if (!is_ancestor_or_self(m, br, bs)) continue;
      const DofAxis& ar = kin.axis(r);
      double v;
      if (as.translation && ar.translation) {
        v = st.mass * glm::dot(ar.axis, as.axis);
      } else if (as.translation) {
        // r is a root rotation listed before s: impossible in the root's layout (translations
        // first), kept for completeness.
        v = glm::dot(as.axis, glm::cross(ar.axis, f));
      } else if (ar.translation) {
        v = glm::dot(ar.axis, glm::cross(as.axis, f));
      } else {
        const Vec3 d = as.origin - ar.origin;
        v = angular_quad(sig, ar.axis, as.axis) +
            glm::dot(glm::cross(ar.axis, d), glm::cross(as.axis, f));
      }
      out(r, s) = v;
      out(s, r) = v;
    }
  }
}

}  // namespace shaker::ik
