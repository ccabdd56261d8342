// Fuzz target: rotation.hpp, euler_angles.hpp, units.hpp (rotating vectors, matrices, axis-angle,
// two-vector attitudes, angular distance, Euler angles in all 24 conventions, degrees).
#include <optional>

#include "fuzz_support.hpp"
#include "hamilton/euler_angles.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/units.hpp"

namespace hf = hamilton::fuzz;
using hamilton::Quaternion;

namespace {

/// The rotation of a unit long-double quaternion as Rodrigues' axis and angle (atan2 form).
void axis_angle_ld(const hf::Q4& q, hf::V3& axis, hf::LD& angle) {
  const hf::LD s = q.tail<3>().norm();
  angle = 2 * std::atan2(s, q(0));
  axis = s > 0 ? hf::V3(q.tail<3>() / s) : hf::V3(1, 0, 0);
}

template <class T>
void check_rotation(hf::Bytes& b, hf::Mode m) {
  using V = Eigen::Matrix<T, 3, 1>;
  using M = Eigen::Matrix<T, 3, 3>;
  const char* tn = hf::type_name<T>();
  const Quaternion<T> q = hf::quaternion<T>(b, m);
  const V v = hf::vec3<T>(b, m);
  const std::uint8_t sel = b.u8();

  const V rv = hamilton::rotate(q, v);
  const M r = hamilton::to_rotation_matrix(q);
  const auto cq = hamilton::canonical(q);
  if (!hf::any_nan(q)) {
    const bool neg = !(cq.w() == q.w() && cq.x() == q.x() && cq.y() == q.y() && cq.z() == q.z());
    HAMILTON_FUZZ_CHECK(hf::is_canonical(cq), "canonical(q)", "w > 0, ties by first non-zero of x, y, z",
                        "(%a %a %a %a)", double(cq.w()), double(cq.x()), double(cq.y()), double(cq.z()));
    HAMILTON_FUZZ_CHECK(!neg || (cq.w() == -q.w() && cq.x() == -q.x() && cq.y() == -q.y() && cq.z() == -q.z()),
                        "canonical(q)", "q or -q exactly", "neither");
  }
  // NaN in q propagates to rotate and to the matrix.
  if (hf::any_nan(q)) {
    HAMILTON_FUZZ_CHECK(!rv.allFinite() && !r.allFinite(), "rotate / to_rotation_matrix", "NaN q propagates",
                        "finite result");
  }
  // checked_rotate: nullopt iff q not unit within tol or anything non-finite.
  const auto cr = hamilton::checked_rotate(q, v);
  if (!hf::finite(q) || !v.allFinite()) {
    HAMILTON_FUZZ_CHECK(!cr, "checked_rotate", "nullopt for NaN/Inf in q or v", "has a value");
  }
  // checked_from_axis_angle: zero axis -> nullopt; to_axis_angle of NaN -> NaN.
  const T angle_in = hf::scalar<T>(b, m);
  const auto caa = hamilton::checked_from_axis_angle(v, angle_in);
  if (v.x() == T(0) && v.y() == T(0) && v.z() == T(0)) {
    HAMILTON_FUZZ_CHECK(!caa, "checked_from_axis_angle", "nullopt for a zero axis", "has a value");
  }
  const auto cta = hamilton::checked_to_axis_angle(q);
  const T qn2 = q.squared_norm();
  HAMILTON_FUZZ_CHECK(cta.has_value() == (std::isfinite(qn2) && qn2 >= std::numeric_limits<T>::min()),
                      "checked_to_axis_angle", "nullopt iff q zero, non-finite, or |q|^2 over/underflows",
                      "has_value %d for |q|^2 = %a", int(cta.has_value()), double(qn2));
  if (cta) {
    HAMILTON_FUZZ_CHECK(cta->angle >= T(0) && cta->angle <= hamilton::detail::pi<T>() &&
                            std::fabs(hf::ld(cta->axis).norm() - 1) <= 4 * hf::eps<T>(),
                        "checked_to_axis_angle", "angle in [0, pi], unit axis", "angle %a |axis| %Lg",
                        double(cta->angle), hf::ld(cta->axis).norm());
  }
  // checked_to_euler_angles: nullopt for zero / non-finite.
  const auto seq = static_cast<hamilton::EulerSequence>(sel % 12);
  const auto frame = (sel & 0x10u) ? hamilton::EulerFrame::extrinsic : hamilton::EulerFrame::intrinsic;
  const auto ce = hamilton::checked_to_euler_angles(q, seq, frame);
  if (!hf::finite(q) || (q.w() == T(0) && q.x() == T(0) && q.y() == T(0) && q.z() == T(0))) {
    HAMILTON_FUZZ_CHECK(!ce, "checked_to_euler_angles", "nullopt for zero or non-finite q", "has a value");
  }
  // checked_from_rotation_matrix on an arbitrary matrix (raw / edge entries).
  M a;
  for (int i = 0; i < 9; ++i) a(i) = hf::scalar<T>(b, m);
  if (m == hf::Mode::valid) a = r;  // a rotation: must be accepted
  const auto chk = hamilton::checked_from_rotation_matrix(a);
  if (!a.allFinite()) {
    HAMILTON_FUZZ_CHECK(chk.status == hamilton::RotationMatrixStatus::non_finite && hf::all_nan(chk.quaternion),
                        "checked_from_rotation_matrix", "non_finite and all-NaN for NaN/Inf entries", "status %d",
                        int(chk.status));
  } else {
    HAMILTON_FUZZ_CHECK(chk.status != hamilton::RotationMatrixStatus::non_finite, "checked_from_rotation_matrix",
                        "non_finite only for NaN/Inf entries", "non_finite for a finite matrix");
    const hf::LD det = hf::ld(a.col(0)).dot(hf::ld(a.col(1)).cross(hf::ld(a.col(2))));
    // det R computed in T has a sign only where |det| is well above T's rounding of it
    // (16 ε · Hadamard bound); it is asserted here only where det of the matrix scaled by its largest
    // entry is a normal number of T. (Matrices that mix normal and subnormal entries, whose det
    // underflows, are covered by tests/test_bad_input.cpp: the sign comes from row and column scaling.)
    const hf::LD hadamard = hf::ld(a.col(0)).norm() * hf::ld(a.col(1)).norm() * hf::ld(a.col(2)).norm();
    const hf::LD amax = hf::LD(a.cwiseAbs().maxCoeff());
    const bool det_resolvable = amax > 0 && std::fabs(det) > 16 * hf::eps<T>() * hadamard &&
                                std::fabs(det) / (amax * amax * amax) >= hf::LD(std::numeric_limits<T>::min()) * 1e3L;
    if (chk.status == hamilton::RotationMatrixStatus::reflection) {
      HAMILTON_FUZZ_CHECK((det <= 0 || !det_resolvable) && hf::all_nan(chk.quaternion), "checked_from_rotation_matrix",
                          "reflection only for det < 0, quaternion all-NaN", "det %Lg (Hadamard bound %Lg); R = [%a %a %a; %a %a %a; %a %a %a]",
                          det, hadamard, double(a(0, 0)), double(a(0, 1)), double(a(0, 2)),
                          double(a(1, 0)), double(a(1, 1)), double(a(1, 2)), double(a(2, 0)), double(a(2, 1)),
                          double(a(2, 2)));
    } else {
      // ok or not_orthonormal: a unit quaternion, canonical (w >= 0) for every finite R.
      HAMILTON_FUZZ_CHECK(det >= 0 || !det_resolvable, "checked_from_rotation_matrix",
                          "det < 0 reported as reflection (at every scale)",
                          "status %d with det %Lg (Hadamard bound %Lg); R = [%a %a %a; %a %a %a; %a %a %a]",
                          int(chk.status), det, hadamard, double(a(0, 0)), double(a(0, 1)), double(a(0, 2)),
                          double(a(1, 0)), double(a(1, 1)), double(a(1, 2)), double(a(2, 0)), double(a(2, 1)),
                          double(a(2, 2)));
      // The all-zero matrix has no nearest rotation: documented all-NaN (not_orthonormal).
      const bool all_zero = (a.array() == T(0)).all();
      HAMILTON_FUZZ_CHECK(!all_zero || hf::all_nan(chk.quaternion), "checked_from_rotation_matrix",
                          "all-NaN quaternion for the all-zero matrix", "status %d", int(chk.status));
      HAMILTON_FUZZ_CHECK(all_zero || (hf::finite(chk.quaternion) && hf::unit_error_eps(chk.quaternion) <= 8 &&
                                       chk.quaternion.w() >= T(0)),
                          "checked_from_rotation_matrix", "unit quaternion, w >= 0, for every finite R",
                          "status %d, q = (%a %a %a %a)", int(chk.status), double(chk.quaternion.w()),
                          double(chk.quaternion.x()), double(chk.quaternion.y()), double(chk.quaternion.z()));
    }
  }
  if (m == hf::Mode::valid) {
    HAMILTON_FUZZ_CHECK(chk.ok(), "checked_from_rotation_matrix", "ok for R(q) of a unit q (default tol)",
                        "status %d, orthonormality error %a", int(chk.status), double(chk.orthonormality_error));
  }

  if (m != hf::Mode::valid) return;
  // ---- Accuracy on unit q (|q| = 1 within 2ε after rounding) and moderate v -------------------
  const hf::Q4 ql = hf::ld(q) / hf::ld(q).norm();
  hf::V3 axis;
  hf::LD angle;
  axis_angle_ld(ql, axis, angle);
  const hf::V3 vl = hf::ld(v);
  const hf::LD vn = vl.norm();
  // rotate: a dozen roundings on top of the q's own rounding (|q|² = 1 ± 4ε scales q v q*): 16ε|v|.
  if (vn > 0) {
    const hf::LD e = (hf::ld(rv) - hf::ref_rodrigues(axis, angle, vl)).norm() / (vn * hf::eps<T>());
    hf::record(tn[0] == 'f' ? "rotate vs Rodrigues float" : "rotate vs Rodrigues double", e);
    HAMILTON_FUZZ_CHECK(e <= 16, "rotate(q, v)", "Rodrigues within 16 eps |v|", "%Lg eps", e);
    const V ri = hamilton::rotate_inverse(q, rv);
    const hf::LD ei = (hf::ld(ri) - vl).norm() / (vn * hf::eps<T>());
    HAMILTON_FUZZ_CHECK(ei <= 32, "rotate_inverse(q, rotate(q, v))", "v within 32 eps |v| (two rotations)",
                        "%Lg eps", ei);
    // rotate_points: same rotation as rotate within the same tolerance.
    Eigen::Matrix<T, 3, 2> pts;
    pts << v, rv;
    const Eigen::Matrix<T, 3, 2> rp = hamilton::rotate_points(q, pts);
    const hf::LD ep = (hf::ld(rp.col(0)) - hf::ref_rodrigues(axis, angle, vl)).norm() / (vn * hf::eps<T>());
    HAMILTON_FUZZ_CHECK(ep <= 16, "rotate_points(q, P)", "Rodrigues within 16 eps |p|", "%Lg eps", ep);
  }
  // to_rotation_matrix: Euler–Rodrigues matrix of q/|q|, entries within 8ε (q's rounding: 4ε).
  const hf::LD em = (r.template cast<hf::LD>() - hf::ref_matrix(ql)).cwiseAbs().maxCoeff() / hf::eps<T>();
  hf::record(tn[0] == 'f' ? "to_rotation_matrix float" : "to_rotation_matrix double", em);
  HAMILTON_FUZZ_CHECK(em <= 8, "to_rotation_matrix(q)", "Euler-Rodrigues matrix within 8 eps", "%Lg eps", em);
  // from_rotation_matrix(R(q)) = canonical(q): Shepperd's method, a few ε absolute (documented);
  // R itself carries 8ε, so 16ε.
  const Quaternion<T> fq = hamilton::from_rotation_matrix(r);
  const hf::LD ef = hf::quat_error_eps(fq, ql);
  hf::record(tn[0] == 'f' ? "from_rotation_matrix(R(q)) float" : "from_rotation_matrix(R(q)) double", ef);
  HAMILTON_FUZZ_CHECK(ef <= 16 && fq.w() >= T(0), "from_rotation_matrix(R(q))", "+-q within 16 eps, w >= 0",
                      "%Lg eps, w = %a", ef, double(fq.w()));
  // to_axis_angle / from_axis_angle: θ = 2 atan2(|q⃗|, w) accurate to a few ε over the whole range.
  const auto aa = hamilton::to_axis_angle(q);
  const hf::LD ea = std::fabs(hf::LD(aa.angle) - (angle > hf::LD(M_PI) ? 2 * hf::LD(M_PI) - angle : angle)) / hf::eps<T>();
  hf::record(tn[0] == 'f' ? "to_axis_angle angle float" : "to_axis_angle angle double", ea);
  HAMILTON_FUZZ_CHECK(ea <= 8, "to_axis_angle(q)", "angle within 8 eps", "%Lg eps", ea);
  const Quaternion<T> back = hamilton::from_axis_angle(aa.axis, aa.angle);
  const hf::LD eb = hf::quat_error_eps(back, ql);
  HAMILTON_FUZZ_CHECK(eb <= 8, "from_axis_angle(to_axis_angle(q))", "+-q within 8 eps", "%Lg eps", eb);
  // from_two_vectors(v, rv): R(q) v̂ = r̂v̂ within a few ε for every pair (also antiparallel).
  if (vn > 0) {
    const bool anti = (sel & 0x20u) != 0;
    const V target = anti ? V(-v) : rv;
    const Quaternion<T> tq = hamilton::from_two_vectors(v, target);
    const hf::V3 got = hf::ref_matrix(hf::ld(tq) / hf::ld(tq).norm()) * (vl / vn);
    const hf::V3 want = hf::ld(target) / hf::ld(target).norm();
    const hf::LD et = (got - want).norm() / hf::eps<T>();
    hf::record(tn[0] == 'f' ? "from_two_vectors float" : "from_two_vectors double", et);
    HAMILTON_FUZZ_CHECK(et <= 16 && hf::is_canonical(tq) && hf::unit_error_eps(tq) <= 4, "from_two_vectors(a, b)",
                        "R(q) a^ = b^ within 16 eps, canonical, unit", "%Lg eps (antiparallel %d)", et, int(anti));
  }
  // angular_distance(p, q) against 2 atan2(|vec(p* q)|, |w|) in long double; same_rotation(q, -q).
  const Quaternion<T> p = hf::unit_quaternion<T>(b);
  const hf::LD ed = std::fabs(hf::LD(hamilton::angular_distance(p, q)) -
                              hf::ref_angle_between(hf::ld(p) / hf::ld(p).norm(), ql)) / hf::eps<T>();
  hf::record(tn[0] == 'f' ? "angular_distance float" : "angular_distance double", ed);
  HAMILTON_FUZZ_CHECK(ed <= 8, "angular_distance(p, q)", "within 8 eps (atan2 form)", "%Lg eps", ed);
  HAMILTON_FUZZ_CHECK(hamilton::same_rotation(q, Quaternion<T>(-q.w(), -q.x(), -q.y(), -q.z())), "same_rotation(q, -q)",
                      "true", "false");
  // Euler angles: ranges, and from_euler_angles(to_euler_angles(q)) = ±q within a few ε (also at
  // gimbal lock, documented). Ranges: first/third in (−π, π]; middle [−π/2, π/2] or [0, π].
  const Eigen::Matrix<T, 3, 1> ang = hamilton::to_euler_angles(q, seq, frame);
  const T pi = hamilton::detail::pi<T>();
  const bool proper = (sel % 12) >= 6;
  HAMILTON_FUZZ_CHECK(ang(0) > -pi && ang(0) <= pi && ang(2) > -pi && ang(2) <= pi &&
                          (proper ? (ang(1) >= T(0) && ang(1) <= pi) : (ang(1) >= -pi / 2 && ang(1) <= pi / 2)),
                      "to_euler_angles(q, seq, frame)", "documented ranges", "seq %d frame %d angles %a %a %a",
                      int(sel % 12), int(frame), double(ang(0)), double(ang(1)), double(ang(2)));
  const Quaternion<T> qe = hamilton::from_euler_angles(seq, frame, ang);
  const hf::LD ee = hf::quat_error_eps(qe, ql);
  hf::record(tn[0] == 'f' ? "euler round trip float" : "euler round trip double", ee);
  // 16ε: three half-angle sin/cos (1ε each, scaled by the angle's own error ≤ 4ε) and two products.
  HAMILTON_FUZZ_CHECK(ee <= 16 && hf::is_canonical(qe), "from_euler_angles(to_euler_angles(q))",
                      "+-q within 16 eps, canonical", "seq %d frame %d: %Lg eps", int(sel % 12), int(frame), ee);
  // Units: deg(x) = x·π/180 rounded once; to_deg(deg(x)) ≈ x within 2ε relative.
  const T d = v.x() * T(100);
  const hf::LD ed2 = std::fabs(hf::LD(hamilton::deg(d)) - hf::LD(d) * hamilton::detail::kRadiansPerDegree);
  HAMILTON_FUZZ_CHECK(ed2 <= std::fabs(hf::LD(d)) * hamilton::detail::kRadiansPerDegree * hf::eps<T>() / 2 + 1e-300L,
                      "deg(x)", "x pi/180 correctly rounded", "off by %Lg", ed2);
  const hf::LD er = std::fabs(hf::LD(hamilton::to_deg(hamilton::deg(d))) - hf::LD(d));
  HAMILTON_FUZZ_CHECK(er <= 2 * std::fabs(hf::LD(d)) * hf::eps<T>(), "to_deg(deg(x))", "x within 2 eps relative",
                      "off by %Lg", er);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hf::run(data, size, [](hf::Bytes& b, hf::Mode m, auto tag) { check_rotation<decltype(tag)>(b, m); });
}
